// SPDX-License-Identifier: BSD-3-Clause
// Interactive placement end to end in headless Chromium (software WebGL): a base moved 40 times,
// a task moved 10 times as during a drag and 10 times as at its end, through the page's gizmo
// path, each time waiting for the answer to be drawn. Reports the round trip (move to drawn
// frame), the server's own time per request, the time from the answer's arrival to the frame
// that shows it and the time one frame takes to render, as in BENCHMARKS.md.
// Usage: node bench/live_bench.mjs REULEAUX CHROMIUM [view options...] (a robot, tasks and an
// inverse map among them)

import path from 'node:path';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import { startViewer } from '../tests/viewer/server.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const require = createRequire(path.resolve(here, '../viewer/package.json'));
const puppeteer = require('puppeteer-core');
const [binary, chromium, ...viewArgs] = process.argv.slice(2);

const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const server = await startViewer(binary, viewArgs);
const browser = await puppeteer.launch({ executablePath: chromium, headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--window-size=1280,800'] });
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 800 });
  await page.goto(server.url);
  await page.waitForFunction(() => window.reuleaux.stats.ready && window.reuleaux.stats.evaluated, { timeout: 300000 });
  const result = await page.evaluate(async () => {
    const { live, stats } = window.reuleaux;
    const frame = () => new Promise((r) => requestAnimationFrame(() => r()));
    const until = async (ok) => { while (!ok()) await new Promise((r) => setTimeout(r, 0)); };
    const start = live.basePose();
    const base = [];
    const frames = [];
    for (let k = 0; k < 40; ++k) {
      const n = stats.evaluations;
      const p = { ...start, position: [start.position[0] + 0.005 * (k % 10), start.position[1], start.position[2]] };
      const t0 = performance.now();
      live.moveBase(p);
      await until(() => stats.evaluations > n);
      await frame();
      base.push(performance.now() - t0);
      frames.push(stats.answerToFrameMs);
    }
    const task0 = live.state.tasks[0];
    const moveTask = async (dragging) => {
      const times = [];
      const server = [];
      for (let k = 0; k < 10; ++k) {
        const n = stats.placements;
        const p = { ...task0, position: [task0.position[0], task0.position[1] + 0.005 * k, task0.position[2]] };
        const t0 = performance.now();
        live.moveTask(0, p, { dragging });
        await until(() => stats.placements > n && live.idle());
        await frame();
        times.push(performance.now() - t0);
        server.push(live.state.timings.place[live.state.timings.place.length - 1]);
      }
      return { times, server };
    };
    const dragging = await moveTask(true);
    const released = await moveTask(false);
    window.reuleaux.frameTimes(2);
    const render = window.reuleaux.frameTimes(10);
    return { base, dragging, released, frames, render, server: live.state.timings, tasks: live.state.tasks.length };
  });
  console.log(`${result.tasks} tasks`);
  console.log(`base move -> drawn: median ${median(result.base).toFixed(1)} ms (40 moves); server evaluate median ${median(result.server.evaluate).toFixed(2)} ms`);
  for (const [name, r] of [['while dragging (no refinement)', result.dragging], ['drag released (refined)', result.released]]) {
    console.log(`task move ${name} -> best bases drawn: median ${median(r.times).toFixed(1)} ms (10 moves); server place median ${median(r.server).toFixed(1)} ms`);
  }
  console.log(`answer arrived -> next frame drawn: median ${median(result.frames).toFixed(1)} ms; one frame of this scene renders in ${median(result.render).toFixed(1)} ms (median of 10)`);
} finally {
  server.stop();
  await browser.close();
}
