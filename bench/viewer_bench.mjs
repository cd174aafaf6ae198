// SPDX-License-Identifier: BSD-3-Clause
// Viewer benchmark in headless Chromium with software WebGL (SwiftShader): page ready time,
// frame time (still, and while the camera moves) and filter time with a map, as in BENCHMARKS.md.
// Usage: node bench/viewer_bench.mjs REULEAUX CHROMIUM MAP.h5 [view options...]
// REULEAUX_BENCH_SCREENSHOT=FILE.png also saves the last page's screenshot.

import fs from 'node:fs';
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
  const readies = [];
  let result = null;
  for (let run = 0; run < 3; ++run) {
    const page = await browser.newPage();
    await page.setViewport({ width: 1280, height: 800 });
    await page.goto(server.url);
    await page.waitForFunction(() => window.reuleaux.stats.ready || window.reuleaux.stats.error, { timeout: 300000 });
    const stats = await page.evaluate(() => window.reuleaux.stats);
    if (stats.error) throw new Error(stats.error);
    readies.push(stats.readyMs);
    if (run === 2) {
      result = await page.evaluate(() => {
        const r = window.reuleaux;
        r.frameTimes(3);
        const frames = r.frameTimes(20);
        const map = r.maps[0];
        map.setMoving(true);
        const moving = r.frameTimes(20);
        const drawnMoving = map.drawn;
        map.setMoving(false);
        map.group.visible = false;
        const withoutMap = r.frameTimes(10);
        map.group.visible = true;
        const t0 = performance.now();
        for (let i = 0; i < 5; ++i) { map.state.dMin = 10 * i; map.update(); }
        const filter = (performance.now() - t0) / 5;
        map.state.dMin = 0;
        map.update();
        return { stats: r.stats, frames, moving, drawnMoving, filter, withoutMap };
      });
      // A drag: the camera turns a little before each of 30 frames, as the orbit controls turn
      // it. Each frame is waited for (a pixel read back), as a browser paces its frames by how
      // fast they are drawn; the view finds itself slow from the frame intervals.
      result.drag = await page.evaluate(() => {
        const { view, maps } = window.reuleaux;
        const gl = view.renderer.getContext();
        const one = new Uint8Array(4);
        const target = view.controls.target;
        const stamps = [];
        const drawn = [];
        for (let i = 0; i < 30; ++i) {
          const p = view.camera.position;
          const x = p.x - target.x, y = p.y - target.y, a = 0.02;
          p.x = target.x + x * Math.cos(a) - y * Math.sin(a);
          p.y = target.y + x * Math.sin(a) + y * Math.cos(a);
          view.controls.update();
          view.renderNow();
          gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, one);
          stamps.push(performance.now());
          drawn.push(maps[0].drawn);
        }
        const intervals = stamps.slice(1).map((t, i) => t - stamps[i]);
        return { intervals, drawn, slow: view.slow };
      });
      if (process.env.REULEAUX_BENCH_SCREENSHOT) {
        const png = await page.evaluate(() => window.reuleaux.screenshot());
        fs.writeFileSync(process.env.REULEAUX_BENCH_SCREENSHOT, Buffer.from(png.slice(png.indexOf(',') + 1), 'base64'));
      }
    }
    await page.close();
  }
  const { stats, frames, moving, drawnMoving, filter, withoutMap } = result;
  console.log(`spheres ${stats.spheres}, links ${stats.links}, canvas 980x800`);
  console.log(`page ready (navigation start to first full frame): median ${median(readies).toFixed(0)} ms of ${readies.map((x) => x.toFixed(0)).join(', ')}`);
  console.log(`phases of the last load (ms since navigation start): ${JSON.stringify(stats.timings)}`);
  console.log(`frame time: median ${median(frames).toFixed(1)} ms, min ${Math.min(...frames).toFixed(1)} ms, max ${Math.max(...frames).toFixed(1)} ms (20 frames)`);
  console.log(`frame time while the camera moves (${drawnMoving} spheres drawn): median ${median(moving).toFixed(1)} ms, max ${Math.max(...moving).toFixed(1)} ms (20 frames)`);
  const { intervals, drawn, slow } = result.drag;
  const reduced = intervals.filter((_, i) => drawn[i + 1] < stats.spheres);
  console.log(`drag of 30 frames: the view ${slow ? 'found itself slow' : 'stayed at full detail'}; frames with all spheres: ` +
    `${drawn.filter((d) => d === stats.spheres).length}, then ${reduced.length} frames of ${drawn[drawn.length - 1]} spheres, ` +
    `median interval ${reduced.length ? median(reduced).toFixed(1) : '-'} ms (first interval ${intervals[0].toFixed(0)} ms)`);
  console.log(`frame time without the map: median ${median(withoutMap).toFixed(1)} ms (10 frames)`);
  console.log(`D filter re-pack of all spheres: ${filter.toFixed(1)} ms`);
} finally {
  server.stop();
  await browser.close();
}
