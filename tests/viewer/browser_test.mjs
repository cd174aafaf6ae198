// SPDX-License-Identifier: BSD-3-Clause
// The viewer in a real browser (headless Chromium, software WebGL): served by `reuleaux view`
// and as an exported page from a file:// URL. Checks that the page loads without console
// errors, reports the scene the files hold (links, spheres, capability cones, tasks, bases) in
// window.reuleaux.stats and the data-* attributes of <html>, and that the robot and the spheres
// are visible in the screenshot. A robot whose COLLADA meshes carry a texture shows its colours,
// served and exported. Usage: node browser_test.mjs REULEAUX FIXTURE_DIR CHROMIUM VIEWER_DIR
// (VIEWER_DIR holds node_modules with puppeteer-core).

import fs from 'node:fs';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { createRequire } from 'node:module';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { startViewer, fixtureArgs, check, finish } from './server.mjs';

const [binary, dir, chromium, viewerDir] = process.argv.slice(2);
const require = createRequire(path.resolve(viewerDir, 'package.json'));
const puppeteer = require('puppeteer-core');
const fixtures = JSON.parse(fs.readFileSync(`${dir}/fixtures.json`, 'utf8'));
const placement = JSON.parse(fs.readFileSync(`${dir}/placement.json`, 'utf8'));
const expected = { links: fixtures.links, spheres: fixtures.spheres, cones: fixtures.cones, tasks: placement.tasks.length,
  bases: placement.bases.length };

// Software WebGL (SwiftShader through ANGLE) works in Debian's chromium without a GPU.
const chromeFlags = ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
  '--window-size=1280,800'];
const failures = [];

/// Opens `url` and waits until the page is ready; checks that it reports no error and that the
/// console and the network saw none.
async function openPage(browser, url, label) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 800 });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  page.on('response', (r) => { if (r.status() >= 400) errors.push(`${r.status()} ${r.url()}`); });
  const t0 = Date.now();
  await page.goto(url);
  await page.waitForFunction(() => window.reuleaux && (window.reuleaux.stats.ready || window.reuleaux.stats.error),
    { timeout: 60000 });
  const readyMs = Date.now() - t0;
  const stats = await page.evaluate(() => window.reuleaux.stats);
  check(failures, !stats.error, `${label}: the page reports an error: ${stats.error}`);
  check(failures, errors.length === 0, `${label}: ${errors.join('; ')}`);
  return { page, readyMs, stats };
}

/// Decodes a PNG data URL in the page and counts its pixels whose hue is near each of `hues`
/// (saturated, not dark) and its light grey ones (brighter than the floor grid).
async function pixelCensus(page, png, hues) {
  return page.evaluate(async (dataUrl, wanted) => {
    const image = new Image();
    image.src = dataUrl;
    await image.decode();
    const canvas = document.createElement('canvas');
    canvas.width = image.width;
    canvas.height = image.height;
    const ctx = canvas.getContext('2d');
    ctx.drawImage(image, 0, 0);
    const px = ctx.getImageData(0, 0, image.width, image.height).data;
    const counts = wanted.map(() => 0);
    let grey = 0;
    for (let i = 0; i < px.length; i += 4) {
      const r = px[i], g = px[i + 1], b = px[i + 2];
      const max = Math.max(r, g, b), min = Math.min(r, g, b);
      if (max - min < 0.1 * max) { if (max > 150) ++grey; continue; }
      if ((max - min) / max < 0.6 || max < 64) continue;
      const d = max - min;
      let h = max === r ? ((g - b) / d) % 6 : max === g ? (b - r) / d + 2 : (r - g) / d + 4;
      h = (h * 60 + 360) % 360;
      wanted.forEach((c, k) => { if (Math.min(Math.abs(h - c), 360 - Math.abs(h - c)) < 12) ++counts[k]; });
    }
    return { width: image.width, height: image.height, counts, grey };
  }, png, hues);
}

async function checkPage(browser, url, label) {
  const { page, readyMs, stats } = await openPage(browser, url, label);
  for (const key of Object.keys(expected)) {
    check(failures, stats[key] === expected[key], `${label}: stats.${key} = ${stats[key]}, expected ${expected[key]}`);
  }
  const attrs = await page.evaluate(() => ({ ...document.documentElement.dataset }));
  check(failures, attrs.ready === 'true', `${label}: data-ready = ${attrs.ready}`);
  for (const key of Object.keys(expected)) {
    check(failures, attrs[key] === String(expected[key]), `${label}: data-${key} = ${attrs[key]}, expected ${expected[key]}`);
  }

  // Cut the map open along its y axis so the robot at its base shows: the half on the camera's
  // side goes (which half that is depends on the base's heading). Then look at the picture.
  await page.evaluate(() => {
    const { maps, view } = window.reuleaux;
    const map = maps[0];
    map.group.updateMatrixWorld(true);
    const camera = view.camera.position.clone().applyMatrix4(map.group.matrixWorld.clone().invert());
    if (camera.y > 0) map.state.clip.max[1] = 0;
    else map.state.clip.min[1] = 0;
    map.update();
  });
  // While the camera moves on a slow view, the map draws an even sample of its spheres (here a
  // quarter), and all of them again once the camera has stopped; on a fast view, all of them
  // all the time.
  const moving = await page.evaluate(async () => {
    const { maps, view } = window.reuleaux;
    const map = maps[0];
    const move = async (slow) => {
      view.slow = slow;
      view.camera.position.z += 0.05;
      view.controls.update();
      const during = { moving: view.moving, drawn: map.drawn, pixels: window.reuleaux.layerPixels('maps') };
      await new Promise((resolve) => setTimeout(resolve, 600));
      return { during, after: { moving: view.moving, drawn: map.drawn } };
    };
    const all = map.drawn;
    map.movingBudget = Math.floor(map.visible / 4);
    const fast = await move(false);
    const slow = await move(true);
    return { all, visible: map.visible, budget: map.movingBudget, fast, slow };
  });
  check(failures, moving.all === moving.visible && moving.visible > 100, `${label}: before a move ${moving.all} of ${moving.visible} spheres drawn`);
  check(failures, moving.fast.during.moving && moving.fast.during.drawn === moving.visible,
    `${label}: while moving on a fast view ${JSON.stringify(moving.fast.during)} of ${moving.visible}`);
  check(failures, moving.slow.during.moving && moving.slow.during.drawn === moving.budget && moving.slow.during.pixels > 500,
    `${label}: while moving on a slow view ${JSON.stringify(moving.slow.during)}, budget ${moving.budget}`);
  for (const run of ['fast', 'slow']) {
    check(failures, !moving[run].after.moving && moving[run].after.drawn === moving.visible,
      `${label}: after the move (${run} view) ${JSON.stringify(moving[run].after)} of ${moving.visible}`);
  }
  const robotPixels = await page.evaluate(() => window.reuleaux.layerPixels('robot'));
  const mapPixels = await page.evaluate(() => window.reuleaux.layerPixels('maps'));
  check(failures, robotPixels > 2000, `${label}: the robot alone covers ${robotPixels} pixels`);
  check(failures, mapPixels > 2000, `${label}: the map alone covers ${mapPixels} pixels`);
  const png = await page.evaluate(() => window.reuleaux.screenshot());
  check(failures, png.startsWith('data:image/png;base64,'), `${label}: screenshot is not a PNG`);
  const file = path.join(dir, `${label}.png`);
  fs.writeFileSync(file, Buffer.from(png.slice(png.indexOf(',') + 1), 'base64'));
  // Decode the PNG itself and count the pixels of the map's class colours and of the robot's
  // light grey.
  const census = await pixelCensus(page, png, [0, 60, 120, 192, 240]);
  const classesSeen = census.counts.filter((n) => n > 50).length;
  check(failures, classesSeen >= 3, `${label}: screenshot shows ${classesSeen} of the 5 class colours (${census.counts})`);
  check(failures, census.grey > 1000, `${label}: screenshot has ${census.grey} robot-grey pixels`);
  await page.close();
  return { readyMs, robotPixels, mapPixels, census, stats };
}

// The textured robot (tests/viewer/data/textured): a checker of magenta (hue 300) and orange
// (hue 30) on both links. Without its texture the meshes are drawn white-grey.
const textured = fileURLToPath(new URL('./data/textured/textured.urdf', import.meta.url));

async function checkTextured(browser, url, label) {
  const { page, stats } = await openPage(browser, url, label);
  check(failures, stats.links === 3, `${label}: stats.links = ${stats.links}, expected 3`);
  const png = await page.evaluate(() => window.reuleaux.screenshot());
  fs.writeFileSync(path.join(dir, `${label}.png`), Buffer.from(png.slice(png.indexOf(',') + 1), 'base64'));
  const [magenta, orange] = (await pixelCensus(page, png, [300, 30])).counts;
  check(failures, magenta > 2000 && orange > 2000,
    `${label}: the texture's colours cover ${magenta} magenta and ${orange} orange pixels`);
  await page.close();
  return { magenta, orange };
}

let server = null;
const browser = await puppeteer.launch({ executablePath: chromium, headless: true, args: chromeFlags });
try {
  // The viewer of the loaded results (interactive placement has its own test, live_test.mjs).
  server = await startViewer(binary, [...fixtureArgs(dir, fixtures), '--no-live']);
  const served = await checkPage(browser, server.url, 'served');
  server.stop();
  server = null;
  console.log(`served page ready in ${served.readyMs} ms; robot ${served.robotPixels} px, map ${served.mapPixels} px, classes ${served.census.counts}, grey ${served.census.grey}`);

  const page = path.resolve(dir, 'exported.html');
  execFileSync(binary, ['view', '--export', page, ...fixtureArgs(dir, fixtures)], { stdio: 'inherit' });
  const exported = await checkPage(browser, pathToFileURL(page).href, 'exported');
  console.log(`exported page ready in ${exported.readyMs} ms; ${(fs.statSync(page).size / 1e6).toFixed(1)} MB`);

  server = await startViewer(binary, ['--robot', textured, '--no-live']);
  const servedTexture = await checkTextured(browser, server.url, 'textured-served');
  server.stop();
  server = null;
  const texturedPage = path.resolve(dir, 'textured.html');
  execFileSync(binary, ['view', '--export', texturedPage, '--robot', textured], { stdio: 'inherit' });
  const exportedTexture = await checkTextured(browser, pathToFileURL(texturedPage).href, 'textured-exported');
  console.log(`textured robot: served ${servedTexture.magenta}/${servedTexture.orange}, exported ${exportedTexture.magenta}/${exportedTexture.orange} magenta/orange pixels`);

  // A plain `chromium --headless --dump-dom` sees the same attributes.
  const dom = execFileSync(chromium, ['--headless', ...chromeFlags, '--virtual-time-budget=30000',
    '--dump-dom', pathToFileURL(page).href], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'], timeout: 90000, maxBuffer: 256 << 20 });
  const html = /<html[^>]*>/.exec(dom)?.[0] ?? '';
  check(failures, /data-ready="true"/.test(html), `dump-dom: <html> is ${html}`);
  check(failures, html.includes(`data-spheres="${expected.spheres}"`), `dump-dom: <html> is ${html}`);
} finally {
  if (server) server.stop();
  await browser.close();
}
finish(failures, 'browser checks passed');
