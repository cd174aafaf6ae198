// SPDX-License-Identifier: BSD-3-Clause
// Interactive placement end to end in headless Chromium (software WebGL): a base moved 40 times
// and a task moved 20 times through the page's gizmo path, each time waiting for the answer to
// be drawn. Reports the round trip (move to drawn frame), the server's own time per request and
// the time from the answer's arrival to the next frame, as in BENCHMARKS.md.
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
    const task = [];
    for (let k = 0; k < 20; ++k) {
      const n = stats.placements;
      const p = { ...task0, position: [task0.position[0], task0.position[1] + 0.005 * (k % 10), task0.position[2]] };
      const t0 = performance.now();
      live.moveTask(0, p);
      await until(() => stats.placements > n && live.idle());
      await frame();
      task.push(performance.now() - t0);
    }
    return { base, task, frames, server: live.state.timings, tasks: live.state.tasks.length };
  });
  console.log(`${result.tasks} tasks`);
  console.log(`base move -> drawn: median ${median(result.base).toFixed(1)} ms (40 moves); server evaluate median ${median(result.server.evaluate).toFixed(2)} ms`);
  console.log(`task move -> best bases drawn: median ${median(result.task).toFixed(1)} ms (20 moves); server place median ${median(result.server.place).toFixed(1)} ms`);
  console.log(`answer arrived -> next frame: median ${median(result.frames).toFixed(1)} ms`);
} finally {
  server.stop();
  await browser.close();
}
