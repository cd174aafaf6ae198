// SPDX-License-Identifier: BSD-3-Clause
// Starts `reuleaux view` on a free port and returns its address (the first line of its output).

import { spawn } from 'node:child_process';

export function startViewer(binary, args, { timeoutMs = 60000 } = {}) {
  return new Promise((resolve, reject) => {
    const child = spawn(binary, ['view', '--port', '0', ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    let err = '';
    const timer = setTimeout(() => {
      child.kill('SIGTERM');
      reject(new Error(`reuleaux view printed no address within ${timeoutMs} ms: ${err}`));
    }, timeoutMs);
    child.stderr.on('data', (d) => { err += d; });
    child.stdout.on('data', (d) => {
      out += d;
      const newline = out.indexOf('\n');
      if (newline < 0) return;
      clearTimeout(timer);
      const first = out.slice(0, newline);
      const m = /^serving (http:\/\/127\.0\.0\.1:(\d+)\/)$/.exec(first);
      if (!m) {
        child.kill('SIGTERM');
        reject(new Error(`unexpected first line of reuleaux view: '${first}'`));
        return;
      }
      resolve({ url: m[1], port: Number(m[2]), stop: () => child.kill('SIGTERM'), child });
    });
    child.on('exit', (code) => {
      clearTimeout(timer);
      reject(new Error(`reuleaux view exited with ${code}: ${err}`));
    });
  });
}

/// Arguments of `reuleaux view` for the fixtures written by make_fixtures.sh into `dir`.
export function fixtureArgs(dir, fixtures) {
  return ['--robot', fixtures.urdf, '--base', fixtures.base, '--tip', fixtures.tip,
    '--tasks', fixtures.tasks, '--scene', fixtures.scene, '--placement', `${dir}/placement.json`,
    `${dir}/reachability.h5`, `${dir}/inverse_reachability.h5`, `${dir}/capability.h5`];
}

export function check(failures, ok, message) {
  if (!ok) failures.push(message);
  return ok;
}

/// Ends a test script: the failed checks on stderr and exit status 1, or `passed` on stdout.
export function finish(failures, passed) {
  if (failures.length) {
    console.error(`FAILED ${failures.length} check(s):\n  ${failures.join('\n  ')}`);
    process.exit(1);
  }
  console.log(passed);
}
