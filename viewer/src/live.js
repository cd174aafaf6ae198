// SPDX-License-Identifier: BSD-3-Clause
// Interactive placement: drag the robot's base or a task with a transform gizmo and see, while
// dragging, which tasks the base reaches (exact IK, limits, collisions: POST /api/evaluate) and
// where the best bases now are (POST /api/place, with its union map). At most one request per
// endpoint is in flight; while it runs only the newest state waits to be sent. Save writes the
// tasks and the base as the project's task and base files, with the placement result of the
// user method for that base.

import * as THREE from 'three';
import { TransformControls } from 'three/examples/jsm/controls/TransformControls.js';
import { poseMatrix } from './scene.js';
import { makeGhost, setJoints } from './robot_layer.js';
import { createMapLayer } from './map_layer.js';
import { createTasksLayer } from './tasks_layer.js';
import { checkbox, el, section, select } from './panels.js';

/// A sender where the newest request wins: request(payload) sends at once when nothing is in
/// flight, else keeps only the newest payload and sends it when the answer arrives.
export function latestWins(send, onAnswer, onError) {
  let inFlight = false;
  let pending = null;
  const pump = async () => {
    if (inFlight || pending === null) return;
    const payload = pending;
    pending = null;
    inFlight = true;
    try {
      const answer = await send(payload);
      if (answer) onAnswer(answer, payload);
    } catch (err) {
      onError(err);
    } finally {
      inFlight = false;
      pump();
    }
  };
  return {
    request(payload) { pending = payload; pump(); },
    get idle() { return !inFlight && pending === null; },
  };
}

/// POST of JSON; null for 204 (superseded by a newer request), an Error with the server's
/// message otherwise.
async function postJson(path, body) {
  const response = await fetch(path, { method: 'POST', headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify(body) });
  if (response.status === 204) return null;
  const text = await response.text();
  if (!response.ok) {
    let message = text;
    try { message = JSON.parse(text).error; } catch { /* the text itself */ }
    throw new Error(`${path}: ${response.status}: ${message}`);
  }
  return JSON.parse(text);
}

const toPose = (matrix) => {
  const p = new THREE.Vector3();
  const q = new THREE.Quaternion();
  matrix.decompose(p, q, new THREE.Vector3());
  return { position: [p.x, p.y, p.z], orientation_xyzw: [q.x, q.y, q.z, q.w] };
};

const DEG = 180 / Math.PI;
const rpyOf = (pose) => {
  const e = new THREE.Euler().setFromQuaternion(new THREE.Quaternion(...pose.orientation_xyzw), 'ZYX');
  return [e.x, e.y, e.z];
};
const poseFrom = (xyz, rpy) => {
  const q = new THREE.Quaternion().setFromEuler(new THREE.Euler(rpy[0], rpy[1], rpy[2], 'ZYX'));
  return { position: xyz.slice(), orientation_xyzw: [q.x, q.y, q.z, q.w] };
};
/// The pose standing upright at height `z`, turned only about the world z axis.
const upright = (pose, z) => {
  const [, , yaw] = rpyOf(pose);
  return poseFrom([pose.position[0], pose.position[1], z], [0, 0, yaw]);
};

const yamlNumber = (v) => (Number.isFinite(v) ? String(v) : '0');
const yamlPoses = (header, items) => [header, 'frame: world', 'tasks:', ...items.flatMap((t) => [
  `  - name: ${JSON.stringify(t.name)}`,
  `    position: [${t.position.map(yamlNumber).join(', ')}]`,
  `    orientation: [${t.orientation_xyzw.map(yamlNumber).join(', ')}]`,
])].join('\n') + '\n';

function download(name, text, type) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = el('a', { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

export function startLive(ctx) {
  const { info, view, robot, stats, publish, world } = ctx;
  const live = info.live;
  const T_placed_root = live.place === 'root' ? new THREE.Matrix4()
    : poseMatrix(info.robot.T_root_chainbase).invert();
  const fileBases = info.placement ? info.placement.bases : [];
  const state = {
    tasks: info.tasks.map((t) => ({ name: t.name, position: t.position.slice(), orientation_xyzw: t.orientation_xyzw.slice() })),
    task: 0,
    solution: 0,
    evaluation: null,
    bases: fileBases.map((b) => ({ pose: b.pose, root_pose: b.root_pose, reached: b.reached, task_count: b.task_count,
      score: b.score, tasks: b.tasks.map((t) => ({ ...t, solutions: t.solution.length ? [t.solution] : [] })) })),
    method: null,
    n: Math.max(1, Math.min(fileBases.length || 3, live.max_bases)),
    floorZ: 0,
    floorOnly: live.place === 'root' || (info.placement && info.placement.method === 'vertical'),
    error: null,
    timings: { evaluate: [], place: [] },
  };
  // The loaded placement's method, else the vertical one for a robot on the floor.
  state.method = live.methods.includes(info.placement && info.placement.method) ? info.placement.method
    : state.floorOnly && live.methods.includes('vertical') ? 'vertical' : live.methods[0];
  stats.live = true;
  stats.evaluations = 0;
  stats.placements = 0;

  // The placed frame, moved by the gizmo; the robot follows the evaluated base.
  const baseHandle = new THREE.Object3D();
  baseHandle.name = 'base handle';
  const initial = fileBases.length ? fileBases[0].pose
    : toPose(poseMatrix(info.base_pose).multiply(T_placed_root.clone().invert()));
  poseMatrix(initial).decompose(baseHandle.position, baseHandle.quaternion, baseHandle.scale);
  state.baseHeight = initial.position[2];  // a ground robot's base stays at this height
  world.add(baseHandle);
  const basePose = () => { baseHandle.updateMatrixWorld(true); return toPose(baseHandle.matrixWorld); };

  // Tasks: the layer is rebuilt when tasks are added or deleted.
  let tasksLayer = ctx.tasksLayer;
  const rebuildTasks = () => {
    gizmo.detach();
    world.remove(tasksLayer.group);
    dropFromLayer(ctx.layers.tasks, tasksLayer.group);
    tasksLayer.dispose();
    tasksLayer = createTasksLayer(state.tasks);
    world.add(tasksLayer.group);
    ctx.layers.tasks.push(tasksLayer.group);
    stats.tasks = state.tasks.length;
    attachGizmo();
  };

  // ---- gizmo ---------------------------------------------------------------------------------
  const gizmo = new TransformControls(view.camera, view.renderer.domElement);
  gizmo.setSize(0.9);
  world.add(gizmo.getHelper());
  gizmo.addEventListener('change', view.requestRender);
  gizmo.addEventListener('dragging-changed', (e) => {
    view.controls.enabled = !e.value;
    // While a task is dragged the searches skip the local refinement; the full one follows.
    if (!e.value && gizmo.object !== baseHandle) search(false);
  });
  const ui = { target: 'base', mode: 'translate' };
  const attachGizmo = () => {
    const onBase = ui.target === 'base';
    const object = onBase ? baseHandle : tasksLayer.triads[state.task];
    if (!object) { gizmo.detach(); return; }
    gizmo.attach(object);
    gizmo.setMode(ui.mode);
    gizmo.setSpace(ui.mode === 'rotate' && !(onBase && state.floorOnly) ? 'local' : 'world');
    const floor = onBase && state.floorOnly;
    gizmo.showX = !(floor && ui.mode === 'rotate');
    gizmo.showY = !(floor && ui.mode === 'rotate');
    gizmo.showZ = !(floor && ui.mode === 'translate');
    view.requestRender();
  };

  /// The server's time of the last 1,000 answers, for benchmarks.
  const record = (times, ms) => {
    times.push(ms);
    if (times.length > 1000) times.shift();
  };
  const evaluateSender = latestWins((payload) => postJson('/api/evaluate', payload), (answer) => {
    state.arrived = performance.now();
    state.evaluation = answer;
    state.error = null;
    stats.evaluations += 1;
    record(state.timings.evaluate, answer.elapsed_ms);
    showEvaluation();
  }, fail);
  const placeSender = latestWins((payload) => postJson('/api/place', payload), (answer) => {
    state.bases = answer.bases;
    state.error = null;
    stats.placements += 1;
    record(state.timings.place, answer.elapsed_ms);
    stats.bestBase = answer.bases.length ? answer.bases[0].pose : null;
    showPlacement(answer);
  }, fail);
  function fail(err) {
    state.error = err.message;
    stats.liveError = err.message;
    console.warn(`viewer: ${err.message}`);
    publish();
    renderPanel();
  }

  const tasksPayload = () => state.tasks.map((t) => ({ name: t.name, position: t.position, orientation_xyzw: t.orientation_xyzw }));
  const evaluate = () => {
    if (!state.tasks.length) return;
    stats.evaluated = false;
    evaluateSender.request({ base: basePose(), tasks: tasksPayload() });
  };
  // While a drag goes on the searches skip the local refinement (a preview at drag speed).
  const search = (dragging = gizmo.dragging) => {
    if (!state.tasks.length || !live.methods.length) return;
    const payload = { tasks: tasksPayload(), method: state.method, n: state.n, refine: !dragging };
    if (state.method === 'vertical') payload.floor_z = state.floorZ;
    placeSender.request(payload);
  };

  gizmo.addEventListener('objectChange', (event) => {
    const dragging = gizmo.dragging || Boolean(event.dragging);
    if (gizmo.object === baseHandle) {
      if (state.floorOnly) {
        const p = upright(basePose(), state.baseHeight);
        poseMatrix(p).decompose(baseHandle.position, baseHandle.quaternion, baseHandle.scale);
      }
      evaluate();
      renderNumbers();
    } else {
      const i = tasksLayer.triads.indexOf(gizmo.object);
      if (i < 0) return;
      gizmo.object.updateMatrixWorld(true);
      const pose = toPose(gizmo.object.matrixWorld);
      state.tasks[i].position = pose.position;
      state.tasks[i].orientation_xyzw = pose.orientation_xyzw;
      tasksLayer.move(i, pose);
      followTask();
      evaluate();
      search(dragging);
      renderNumbers();
    }
  });

  // ---- drawing the answers -------------------------------------------------------------------
  const setMatrix = (object, matrix) => {
    object.matrixAutoUpdate = false;
    object.matrix.copy(matrix);
    object.updateMatrixWorld(true);
  };
  const drawRobot = () => {
    const e = state.evaluation;
    if (!e) return;
    setMatrix(robot, poseMatrix(e.root_pose));
    setMatrix(ctx.chainFrame, poseMatrix(e.root_pose).multiply(poseMatrix(info.robot.T_root_chainbase)));
    const t = e.tasks[state.task];
    if (t && t.solutions.length) {
      state.solution = Math.min(state.solution, t.solutions.length - 1);
      setJoints(robot, e.joint_names, t.solutions[state.solution]);
    }
  };
  const showEvaluation = () => {
    const e = state.evaluation;
    tasksLayer.setReached(e.tasks.map((t) => t.reached));
    drawRobot();
    stats.reached = e.reached;
    stats.score = e.score;
    stats.solutions = e.total_solutions;
    stats.evaluated = true;
    publish();
    renderPanel();
    // The frame that shows the answer: rendered by the callback requestRender() queues first.
    const arrived = state.arrived;
    view.requestRender();
    requestAnimationFrame(() => { stats.answerToFrameMs = performance.now() - arrived; });
  };

  // Ghost robots at the found bases: the loaded placement's at first, then a pool reused by
  // every answer (cloning a robot per answer would cost more than the search).
  const ghosts = [];
  let unionLayer = null;
  const dropFromLayer = (list, object) => {
    const i = list.indexOf(object);
    if (i >= 0) list.splice(i, 1);
  };
  const disposeTree = (object) => object.traverse((c) => {
    if (c.geometry) c.geometry.dispose();
    if (c.material) c.material.dispose();
  });
  const showPlacement = (answer) => {
    for (const g of ctx.ghosts) { world.remove(g); dropFromLayer(ctx.layers.ghosts, g); }
    ctx.ghosts.length = 0;
    while (ghosts.length < answer.bases.length) {
      const ghost = makeGhost(robot, 0x80c0ff);
      world.add(ghost);
      ctx.layers.ghosts.push(ghost);
      ghosts.push(ghost);
    }
    ghosts.forEach((ghost, i) => {
      const b = answer.bases[i];
      ghost.visible = Boolean(b);
      if (!b) return;
      ghost.name = `live base ${i + 1}`;
      setMatrix(ghost, poseMatrix(b.root_pose));
      const reached = b.tasks.find((t) => t.reached && t.solutions.length);
      if (reached) setJoints(ghost, answer.joint_names, reached.solutions[0]);
    });
    if (unionLayer) {
      world.remove(unionLayer.group);
      dropFromLayer(ctx.layers.maps, unionLayer.group);
      disposeTree(unionLayer.group);
    }
    const u = answer.union;
    const data = new Float32Array(u.voxels);
    unionLayer = createMapLayer({ id: 'live', kind: 'union', file: 'union map (live)', resolution_m: u.resolution_m,
      count: u.count, d_min: 0, d_max: u.d_max }, { count: u.count, stride: 4, data });
    unionLayer.state.size = 0.25;
    unionLayer.update();
    unionLayer.group.userData.shown = ui.union;
    unionLayer.group.visible = ui.union;
    world.add(unionLayer.group);
    ctx.layers.maps.push(unionLayer.group);
    for (const m of ctx.maps) if (m.info.kind === 'union') { m.group.userData.shown = false; m.group.visible = false; }
    stats.union = u.count;
    stats.bases = answer.bases.length;
    publish();
    renderPanel();
    view.requestRender();
  };

  // ---- panel ---------------------------------------------------------------------------------
  const body = section(ctx.panel, 'Interactive placement');
  ctx.panel.insertBefore(body.parentElement, ctx.panel.children[1]);  // first, under the title
  const help = el('div', { class: 'note' }, 'Drag the gizmo: the base (or the selected task). Keys: b base, t task, w move, e rotate.');
  const controls = el('div', {});
  const summary = el('div', { class: 'summary' });
  const taskList = el('div', { class: 'tasks' });
  const editor = el('div', { class: 'editor' });
  const baseTable = el('tbody', {});
  const message = el('div', { class: 'note error-text' });
  body.append(help, controls, summary, el('div', { class: 'note' }, 'tasks from this base (click to select):'), taskList, editor,
    el('div', { class: 'note' }, 'best bases for these tasks (click to move the base there):'),
    el('table', { class: 'bases' }, el('thead', {}, el('tr', {}, el('th', {}, '#'), el('th', {}, 'x, y, z [m]'),
      el('th', {}, 'reached'), el('th', {}, 'score'))), baseTable), message);

  ui.union = true;
  const buildControls = () => {
    controls.replaceChildren();
    select(controls, 'gizmo on', [['base', 'robot base'], ['task', 'selected task']], ui.target,
      (v) => { ui.target = v; attachGizmo(); });
    select(controls, 'gizmo does', [['translate', 'move'], ['rotate', 'rotate']], ui.mode,
      (v) => { ui.mode = v; attachGizmo(); });
    checkbox(controls, 'base on the floor, yaw only', state.floorOnly, (on) => {
      state.floorOnly = on;
      if (on) {
        state.baseHeight = basePose().position[2];
        poseMatrix(upright(basePose(), state.baseHeight)).decompose(baseHandle.position, baseHandle.quaternion, baseHandle.scale);
        evaluate();
      }
      attachGizmo();
    });
    if (live.methods.length) {
      select(controls, 'search method', live.methods.map((m) => [m, m]), state.method,
        (v) => { state.method = v; search(); });
      const n = el('input', { type: 'number', min: 1, max: live.max_bases, step: 1, value: state.n, class: 'num' });
      n.addEventListener('change', () => { state.n = Math.max(1, Math.min(live.max_bases, Math.round(Number(n.value)) || 1)); n.value = state.n; search(); });
      const floor = el('input', { type: 'number', step: 0.01, value: state.floorZ, class: 'num' });
      floor.addEventListener('change', () => { state.floorZ = Number(floor.value) || 0; if (state.method === 'vertical') search(); });
      controls.append(el('label', { class: 'row' }, 'bases ', n, ' floor z [m] ', floor));
      checkbox(controls, 'show the union map', ui.union, (on) => {
        ui.union = on;
        if (unionLayer) { unionLayer.group.userData.shown = on; unionLayer.group.visible = on; view.requestRender(); }
      });
      controls.append(el('button', { onclick: () => search(false) }, 'Search bases'));
    } else {
      controls.append(el('div', { class: 'note' }, 'no inverse reachability map given: no search for bases'));
    }
    controls.append(el('button', { onclick: () => save() }, 'Save tasks + base'));
  };

  const numberInput = (value, onChange, step = 0.01) => {
    const input = el('input', { type: 'number', step, value: Number(value.toFixed(4)), class: 'num' });
    input.addEventListener('change', () => { const v = Number(input.value); if (Number.isFinite(v)) onChange(v); });
    return input;
  };
  const renderNumbers = () => {
    editor.replaceChildren();
    const base = basePose();
    const [br, bp, by] = rpyOf(base);
    const setBase = (pose) => {
      poseMatrix(state.floorOnly ? upright(pose, state.baseHeight) : pose).decompose(baseHandle.position, baseHandle.quaternion, baseHandle.scale);
      evaluate();
      renderNumbers();
      view.requestRender();
    };
    const baseRow = el('div', { class: 'row pose' }, 'base ');
    ['x', 'y', 'z'].forEach((axis, a) => {
      if (state.floorOnly && a === 2) return;
      baseRow.append(`${axis} `, numberInput(base.position[a], (v) => {
        const p = base.position.slice(); p[a] = v; setBase(poseFrom(p, [br, bp, by]));
      }));
    });
    baseRow.append('yaw° ', numberInput(by * DEG, (v) => setBase(poseFrom(base.position, [br, bp, v / DEG])), 1));
    editor.append(baseRow);
    const t = state.tasks[state.task];
    if (!t) return;
    const rpy = rpyOf(t);
    const setTask = (pose) => {
      state.tasks[state.task].position = pose.position;
      state.tasks[state.task].orientation_xyzw = pose.orientation_xyzw;
      tasksLayer.move(state.task, pose);
      evaluate();
      search();
      renderNumbers();
      view.requestRender();
    };
    const name = el('input', { type: 'text', value: t.name, class: 'name' });
    name.addEventListener('change', () => { if (name.value.trim()) { t.name = name.value.trim(); rebuildTasks(); renderPanel(); } });
    const row1 = el('div', { class: 'row pose' }, 'task ', name);
    const row2 = el('div', { class: 'row pose' });
    ['x', 'y', 'z'].forEach((axis, a) => row2.append(`${axis} `, numberInput(t.position[a], (v) => {
      const p = t.position.slice(); p[a] = v; setTask(poseFrom(p, rpy));
    })));
    const row3 = el('div', { class: 'row pose' });
    ['roll°', 'pitch°', 'yaw°'].forEach((axis, a) => row3.append(`${axis} `, numberInput(rpy[a] * DEG, (v) => {
      const r = rpy.slice(); r[a] = v / DEG; setTask(poseFrom(t.position, r));
    }, 1)));
    editor.append(row1, row2, row3);
  };

  const followTask = () => {
    const t = state.tasks[state.task];
    if (t) setMatrix(ctx.taskFrame, poseMatrix(t));
  };
  const selectTask = (i) => {
    state.task = i;
    state.solution = 0;
    followTask();
    if (ui.target === 'task') attachGizmo();
    drawRobot();
    renderPanel();
    renderNumbers();
    view.requestRender();
  };
  const addTask = () => {
    const from = state.tasks[state.task] || { position: [0.5, 0, 0.5], orientation_xyzw: [1, 0, 0, 0] };
    let k = state.tasks.length;
    while (state.tasks.some((t) => t.name === `task${k}`)) ++k;
    state.tasks.push({ name: `task${k}`, position: [from.position[0], from.position[1] + 0.1, from.position[2]],
      orientation_xyzw: from.orientation_xyzw.slice() });
    state.task = state.tasks.length - 1;
    rebuildTasks();
    evaluate();
    search();
    renderPanel();
    renderNumbers();
  };
  const deleteTask = (i) => {
    if (state.tasks.length <= 1) return;
    state.tasks.splice(i, 1);
    state.task = Math.min(state.task, state.tasks.length - 1);
    rebuildTasks();
    evaluate();
    search();
    renderPanel();
    renderNumbers();
  };

  const renderPanel = () => {
    const e = state.evaluation;
    summary.replaceChildren();
    if (e) {
      summary.append(el('div', { class: 'row big' }, `reached ${e.reached} / ${e.task_count}`,
        el('span', { class: 'value' }, `  score ${e.score.toFixed(1)}  ·  ${e.total_solutions} solutions`)));
      const t = e.tasks[state.task];
      if (t && t.solutions.length) {
        summary.append(el('div', { class: 'row' }, el('button', { onclick: () => cycle(-1) }, '◀'),
          ` solution ${state.solution + 1} of ${t.solutions.length} for ${t.name} `,
          el('button', { onclick: () => cycle(1) }, '▶')));
      } else if (t) {
        summary.append(el('div', { class: 'row' }, `${t.name}: not reached from this base`));
      }
    } else {
      summary.append(el('div', { class: 'note' }, 'evaluating…'));
    }
    taskList.replaceChildren();
    state.tasks.forEach((t, i) => {
      const r = e && e.tasks[i] && e.tasks.length === state.tasks.length ? e.tasks[i] : null;
      const status = r ? (r.reached ? 'reached' : 'missed') : '';
      taskList.append(el('div', { class: `row task ${status}${i === state.task ? ' selected' : ''}` },
        el('span', { class: 'grow', onclick: () => selectTask(i) },
          `${r ? (r.reached ? '✔' : '✘') : '·'} ${t.name}${r && r.reached ? ` (${r.solution_count} solutions)` : ''}`),
        el('button', { class: 'small', title: 'delete this task', onclick: () => deleteTask(i) }, '✕')));
    });
    taskList.append(el('button', { onclick: addTask }, 'Add task'));
    baseTable.replaceChildren();
    state.bases.forEach((b, i) => baseTable.append(el('tr', { onclick: () => {
      poseMatrix(b.pose).decompose(baseHandle.position, baseHandle.quaternion, baseHandle.scale);
      state.baseHeight = b.pose.position[2];
      evaluate();
      renderNumbers();
      view.requestRender();
    } }, el('td', {}, String(i + 1)), el('td', {}, b.pose.position.map((v) => v.toFixed(2)).join(', ')),
    el('td', {}, `${b.reached}/${b.task_count}`), el('td', {}, b.score === null ? '–' : Number(b.score).toFixed(1)))));
    message.textContent = state.error ? `error: ${state.error}` : '';
  };
  const cycle = (step) => {
    const t = state.evaluation && state.evaluation.tasks[state.task];
    if (!t || !t.solutions.length) return;
    state.solution = (state.solution + step + t.solutions.length) % t.solutions.length;
    drawRobot();
    renderPanel();
    view.requestRender();
  };

  // ---- save ----------------------------------------------------------------------------------
  const command = () => `reuleaux place --method user --robot ${info.robot.file} --base ${info.robot.base_link} `
    + `--tip ${info.robot.tip_link} --place ${live.place}${live.scene ? ' --scene SCENE.yaml' : ''}`
    + ' --tasks tasks.yaml --bases bases.yaml';
  /// The three files of the current state: {tasks, bases, placement} (texts).
  const savedFiles = async () => {
    const base = basePose();
    const header = `# Written by the Reuleaux viewer. Score this base with:\n#   ${command()}`;
    const placement = await postJson('/api/report', { base, tasks: tasksPayload() });
    return {
      tasks: yamlPoses(header, state.tasks),
      bases: yamlPoses(header, [{ name: 'base', ...base }]),
      placement: `${JSON.stringify(placement, null, 1)}\n`,
    };
  };
  const save = async () => {
    try {
      const files = await savedFiles();
      download('tasks.yaml', files.tasks, 'text/yaml');
      download('bases.yaml', files.bases, 'text/yaml');
      download('placement.json', files.placement, 'application/json');
    } catch (err) { fail(err); }
  };

  window.addEventListener('keydown', (ev) => {
    if (ev.target && (ev.target.tagName === 'INPUT' || ev.target.tagName === 'SELECT')) return;
    const keys = { b: () => { ui.target = 'base'; }, t: () => { ui.target = 'task'; }, w: () => { ui.mode = 'translate'; },
      e: () => { ui.mode = 'rotate'; } };
    if (keys[ev.key]) { keys[ev.key](); buildControls(); attachGizmo(); }
  });

  buildControls();
  renderPanel();
  renderNumbers();
  attachGizmo();
  // The robot at the initial base (in the loaded placement's first solution) until the answer.
  setMatrix(robot, poseMatrix(initial).multiply(T_placed_root));
  setMatrix(ctx.chainFrame, poseMatrix(initial).multiply(T_placed_root).multiply(poseMatrix(info.robot.T_root_chainbase)));
  const first = fileBases.length && fileBases[0].tasks.find((t) => t.solution.length);
  if (first) setJoints(robot, info.placement.joint_names, first.solution);
  // On load: the loaded placement's numbers until the server's answer for the same base.
  if (fileBases.length) stats.reached = fileBases[0].reached;
  publish();
  evaluate();

  /// Test and benchmark hooks: the same paths as the gizmo and the panel.
  const idle = () => evaluateSender.idle && placeSender.idle;
  const moveBase = (pose) => {
    if (ui.target !== 'base') { ui.target = 'base'; buildControls(); attachGizmo(); }
    poseMatrix(pose).decompose(baseHandle.position, baseHandle.quaternion, baseHandle.scale);
    gizmo.dispatchEvent({ type: 'objectChange' });
  };
  /// `dragging`: as a step of a drag still going on (a search without refinement).
  const moveTask = (i, pose, { dragging = false } = {}) => {
    ui.target = 'task';
    selectTask(i);
    poseMatrix(pose).decompose(tasksLayer.triads[i].position, tasksLayer.triads[i].quaternion, tasksLayer.triads[i].scale);
    gizmo.dispatchEvent({ type: 'objectChange', dragging });
  };
  return { state, idle, moveBase, moveTask, basePose, savedFiles, search: () => search(false), addTask, deleteTask, selectTask, cycle,
    gizmo, baseHandle, setFloorOnly: (on) => { state.floorOnly = on; attachGizmo(); }, postJson };
}
