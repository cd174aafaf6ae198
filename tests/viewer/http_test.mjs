// SPDX-License-Identifier: BSD-3-Clause
// HTTP tests of `reuleaux view`: what it serves, and what it refuses. Requests go over raw
// sockets so that paths reach the server exactly as written (no client-side normalisation).
// Usage: node http_test.mjs REULEAUX FIXTURE_DIR

import net from 'node:net';
import fs from 'node:fs';
import { startViewer, fixtureArgs, check, finish as finishTest } from './server.mjs';

const [binary, dir] = process.argv.slice(2);
const fixtures = JSON.parse(fs.readFileSync(`${dir}/fixtures.json`, 'utf8'));

function raw(port, request, { timeoutMs = 10000 } = {}) {
  return new Promise((resolve, reject) => {
    const socket = net.connect(port, '127.0.0.1');
    const chunks = [];
    let done = false;
    const finish = (result) => {
      if (done) return;
      done = true;
      clearTimeout(timer);
      socket.destroy();
      resolve(result);
    };
    const parse = () => {
      const response = Buffer.concat(chunks);
      const end = response.indexOf('\r\n\r\n');
      if (end < 0) return null;
      const head = response.toString('latin1', 0, end);
      const m = /^HTTP\/1\.[01] (\d{3})/.exec(head);
      const length = /\r\ncontent-length: *(\d+)/i.exec(head);
      const body = response.subarray(end + 4);
      return { status: m ? Number(m[1]) : 0, head, body, complete: length && body.length >= Number(length[1]) };
    };
    const timer = setTimeout(() => finish({ status: 0, timedOut: true }), timeoutMs);
    socket.on('connect', () => socket.write(request));
    // A response is complete at its Content-Length: the server may keep the connection open.
    socket.on('data', (d) => {
      chunks.push(d);
      const r = parse();
      if (r && r.complete) finish(r);
    });
    socket.on('error', (e) => { if (!done) { done = true; clearTimeout(timer); reject(e); } });
    socket.on('close', () => finish(parse() ?? { status: 0, head: '', body: Buffer.alloc(0) }));
  });
}

const get = (port, path, headers = '') =>
  raw(port, `GET ${path} HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nConnection: close\r\n${headers}\r\n`);

const server = await startViewer(binary, fixtureArgs(dir, fixtures));
const failures = [];
try {
  const { port } = server;
  // What it serves.
  for (const path of ['/', '/index.html', '/assets/viewer.js', '/assets/viewer.css', '/api/scene',
    '/api/map/0', '/api/map/1', '/api/map/2', '/api/map/3', '/robot/robot.urdf']) {
    const r = await get(port, path);
    check(failures, r.status === 200, `GET ${path}: ${r.status}, expected 200`);
  }
  const scene = JSON.parse((await get(port, '/api/scene')).body.toString('utf8'));
  check(failures, scene.maps[0].count === fixtures.forward_spheres,
    `/api/scene map 0 has ${scene.maps[0].count} spheres, the map file ${fixtures.forward_spheres}`);
  check(failures, scene.maps[2].kind === 'capability' && scene.maps[2].count === fixtures.cones,
    `/api/scene map 2 is ${scene.maps[2].kind} with ${scene.maps[2].count} shapes, the file ${fixtures.cones}`);
  // The union map of the inverse map and the tasks: every occupied voxel, as `place` counted them.
  const placement = JSON.parse(fs.readFileSync(`${dir}/placement.json`, 'utf8'));
  check(failures, scene.maps[3] && scene.maps[3].kind === 'union'
    && scene.maps[3].count === placement.union_map.occupied_voxels,
    `/api/scene map 3: ${JSON.stringify(scene.maps[3] && [scene.maps[3].kind, scene.maps[3].count])}, place counted ${placement.union_map.occupied_voxels} occupied voxels`);
  const cap = (await get(port, '/api/map/2')).body;
  check(failures, cap.readUInt32LE(12) === 8 && cap.length === 16 + 32 * fixtures.cones,
    `/api/map/2: ${cap.length} bytes for ${fixtures.cones} shapes of 8 floats`);
  const map = (await get(port, '/api/map/0')).body;
  check(failures, map.toString('latin1', 0, 4) === 'RXMP' && map.readUInt32LE(8) === fixtures.forward_spheres
    && map.length === 16 + 16 * fixtures.forward_spheres, `/api/map/0: bad header or length ${map.length}`);
  // The served URDF names only served URLs.
  const urdf = (await get(port, '/robot/robot.urdf')).body.toString('utf8');
  const meshes = [...urdf.matchAll(/filename="([^"]*)"/g)].map((m) => m[1]);
  check(failures, meshes.length > 0 || !fixtures.meshes, 'the served URDF names no mesh');
  for (const url of meshes) {
    check(failures, /^\/robot\/mesh\/\d+\.[a-z]+$/.test(url), `served URDF names '${url}'`);
    const r = await get(port, url);
    check(failures, r.status === 200 && r.body.length > 0, `GET ${url}: ${r.status}`);
  }

  // Traversal: 403 or 404, never a file.
  const traversals = [
    '/../../../../etc/passwd', '/assets/../../CMakeCache.txt', '/%2e%2e/%2e%2e/etc/passwd',
    '/assets/%2e%2e%2f%2e%2e%2fCMakeCache.txt', '/robot/mesh/..%2f..%2f..%2fetc%2fpasswd',
    '/%252e%252e/etc/passwd', '//etc/passwd', '/etc/passwd', '/robot/mesh/0.stl/../../../etc/passwd',
    '/assets/..\\..\\etc\\passwd', '/assets/%5c..%5c..%5cetc%5cpasswd', '/index.html%00.png',
    `/${fixtures.urdf}`, '/robot/meshes/ur5/collision/base.stl', '/robot/mesh/999.stl',
    'http://127.0.0.1/../../etc/passwd',
  ];
  for (const path of traversals) {
    const r = await get(port, path);
    check(failures, r.status === 403 || r.status === 404 || r.status === 400,
      `GET ${path}: ${r.status}, expected 403 or 404`);
    check(failures, !/root:.*:0:0:/.test(r.body ? r.body.toString('latin1') : ''), `GET ${path} leaked /etc/passwd`);
  }
  for (const path of ['/../../../../etc/passwd', '/%2e%2e/%2e%2e/etc/passwd', '//etc/passwd',
    '/assets/..\\..\\etc\\passwd', '/index.html%00.png']) {
    const r = await get(port, path);
    check(failures, r.status === 403, `GET ${path}: ${r.status}, expected 403`);
  }

  // Bad requests: 4xx.
  const bad = [
    ['garbage request line', 'GARBAGE\r\n\r\n', 400],
    ['no HTTP version', 'GET /\r\n\r\n', 400],
    ['HTTP/1.1 without Host', 'GET / HTTP/1.1\r\nConnection: close\r\n\r\n', 400],
    ['unknown method', `BREW / HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nConnection: close\r\n\r\n`, 400],
    ['POST to a resource', `POST /api/scene HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nContent-Length: 2\r\nConnection: close\r\n\r\n{}`, 405],
    ['DELETE', `DELETE /api/scene HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nConnection: close\r\n\r\n`, 405],
    ['foreign Host header (DNS rebinding)', `GET /api/scene HTTP/1.1\r\nHost: evil.example:${port}\r\nConnection: close\r\n\r\n`, 403],
    ['oversized URI', `GET /${'a'.repeat(20000)} HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nConnection: close\r\n\r\n`, 414],
    ['oversized body', `GET /api/scene HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nContent-Length: 10000000\r\nConnection: close\r\n\r\n${'x'.repeat(200000)}`, 413],
    ['oversized POST', `POST /api/scene HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nContent-Length: 10000000\r\nConnection: close\r\n\r\n${'x'.repeat(200000)}`, 413],
  ];
  for (const [what, request, expected] of bad) {
    const t0 = Date.now();
    const r = await raw(port, request);
    if (Date.now() - t0 > 2000) console.log(`${what}: answered after ${Date.now() - t0} ms`);
    check(failures, r.status === expected, `${what}: status ${r.status}, expected ${expected}`);
  }
  // Interactive placement: the endpoints answer the numbers `reuleaux place` wrote, and refuse
  // what is not a well-formed JSON request of the page's own origin.
  const post = (path, body, headers = 'Content-Type: application/json\r\n') => {
    const text = typeof body === 'string' ? body : JSON.stringify(body);
    return raw(port, `POST ${path} HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\n${headers}Content-Length: ${Buffer.byteLength(text)}\r\nConnection: close\r\n\r\n${text}`);
  };
  const json = (r) => { try { return JSON.parse(r.body.toString('utf8')); } catch { return null; } };
  const tasks = placement.tasks.map((t) => ({ name: t.name, position: t.position, orientation_xyzw: t.orientation_xyzw }));
  const best = placement.bases[0];
  const basePose = { position: best.position, orientation_xyzw: best.orientation_xyzw };
  const ev = await post('/api/evaluate', { base: basePose, tasks });
  const e = json(ev);
  check(failures, ev.status === 200 && e, `POST /api/evaluate: ${ev.status} ${ev.body}`);
  if (e) {
    check(failures, e.reached === best.reached && Math.abs(e.score - best.score) < 1e-6
      && e.total_solutions === best.total_solutions,
      `/api/evaluate of place's best base: reached ${e.reached}, score ${e.score}, ${e.total_solutions} solutions; place wrote ${best.reached}, ${best.score}, ${best.total_solutions}`);
    best.tasks.forEach((t, i) => check(failures, e.tasks[i].solution_count === t.solution_count
      && e.tasks[i].solutions.length === t.solutions.length,
      `/api/evaluate task ${i}: ${e.tasks[i].solution_count} solutions (${e.tasks[i].solutions.length} listed), place wrote ${t.solution_count} (${t.solutions.length})`));
  }
  const pl = await post('/api/place', { tasks, method: placement.method, n: placement.bases.length });
  const p = json(pl);
  check(failures, pl.status === 200 && p, `POST /api/place: ${pl.status} ${pl.body}`);
  if (p) {
    check(failures, p.bases.length === placement.bases.length, `/api/place: ${p.bases.length} bases, place wrote ${placement.bases.length}`);
    p.bases.forEach((b, i) => {
      const ref = placement.bases[i];
      const d = Math.hypot(...b.pose.position.map((v, k) => v - ref.position[k]));
      check(failures, ref && d < 1e-6 && Math.abs(b.score - ref.score) < 1e-6,
        `/api/place base ${i}: at ${b.pose.position} score ${b.score}; place wrote ${ref && ref.position} score ${ref && ref.score}`);
    });
    check(failures, p.union.count === placement.union_map.occupied_voxels && p.union.voxels.length === 4 * p.union.count,
      `/api/place union map: ${p.union.count} voxels, place counted ${placement.union_map.occupied_voxels}`);
  }
  const rep = await post('/api/report', { base: basePose, tasks });
  const rj = json(rep);
  check(failures, rep.status === 200 && rj && rj.method === 'user' && rj.bases[0].reached === best.reached,
    `POST /api/report: ${rep.status} ${rep.body.toString('utf8').slice(0, 200)}`);
  const refusals = [
    ['not JSON', '/api/evaluate', '{"base": ', undefined, 400, 'not valid JSON'],
    ['no tasks', '/api/evaluate', { base: basePose, tasks: [] }, undefined, 400, "'tasks' must hold 1 to"],
    ['bad quaternion', '/api/evaluate', { base: { position: [0, 0, 0], orientation_xyzw: [0, 0, 0, 3] }, tasks }, undefined, 400, 'not a unit quaternion'],
    ['unknown method', '/api/place', { tasks, method: 'guess' }, undefined, 400, 'guess\\": expected pca, grasp-reachability'],
    ['too many bases', '/api/place', { tasks, n: 1000 }, undefined, 400, "'n' must be an integer from 1 to 20"],
    ['a form post', '/api/place', 'tasks=1', 'Content-Type: application/x-www-form-urlencoded\r\n', 415, 'application/json'],
    ['another site', '/api/place', { tasks }, 'Content-Type: application/json\r\nOrigin: http://evil.example\r\n', 403, 'cross-origin'],
    ['oversized', '/api/place', `{"tasks": "${'x'.repeat(70000)}"}`, undefined, 413, 'too large'],
  ];
  for (const [what, path, body, headers, status, text] of refusals) {
    const r = await post(path, body, headers);
    const bodyText = r.body ? r.body.toString('utf8') : '';
    check(failures, r.status === status && bodyText.includes(text), `${what} (${path}): ${r.status} '${bodyText.slice(0, 160)}', expected ${status} with '${text}'`);
  }

  // A header block that never ends is cut off (bounded work), and the server still answers.
  const slow = await raw(port, `GET / HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nX-Slow: 1\r\n`, { timeoutMs: 15000 });
  check(failures, !slow.timedOut, 'an unfinished request was not cut off within 15 s');
  const after = await get(port, '/api/scene');
  check(failures, after.status === 200, `GET /api/scene after the bad requests: ${after.status}`);
} finally {
  server.stop();
}
finishTest(failures, 'http checks passed');
