// SPDX-License-Identifier: BSD-3-Clause
// The viewer page: loads the scene description from the server (or the exported page), builds
// the layers and the side panel, and publishes its state for tests in window.reuleaux.stats and
// the data-* attributes of <html>.

import * as THREE from 'three';
import { createApi, parseMap } from './api.js';
import { BACKGROUND, createView, poseMatrix } from './scene.js';
import { createMapLayer, LARGE_MAP } from './map_layer.js';
import { chainBaseMatrix, loadRobot, makeGhost, movableJoints, setJoints } from './robot_layer.js';
import { createTasksLayer } from './tasks_layer.js';
import { createSceneObjects } from './scene_objects.js';
import { checkbox, el, legend, metadataTable, section, select, slider } from './panels.js';
import { CLASSES } from './colors.js';
import { startLive } from './live.js';

const stats = { ready: false, links: 0, spheres: 0, cones: 0, union: 0, tasks: 0, bases: 0, reached: null, error: null };

function publish() {
  const root = document.documentElement;
  root.dataset.ready = String(stats.ready);
  root.dataset.links = String(stats.links);
  root.dataset.spheres = String(stats.spheres);
  root.dataset.cones = String(stats.cones);
  root.dataset.tasks = String(stats.tasks);
  root.dataset.bases = String(stats.bases);
  if (stats.reached !== null && stats.reached !== undefined) root.dataset.reached = String(stats.reached);
  root.dataset.evaluated = String(Boolean(stats.evaluated));
  if (stats.error) root.dataset.error = stats.error;
}

function setMatrix(object, matrix) {
  object.matrixAutoUpdate = false;
  object.matrix.copy(matrix);
  object.updateMatrixWorld(true);
}

/// Pixels of the current frame as RGBA bytes (bottom row first).
function readPixels(view) {
  view.renderNow();
  const gl = view.renderer.getContext();
  const w = gl.drawingBufferWidth;
  const h = gl.drawingBufferHeight;
  const pixels = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  return { w, h, pixels };
}

function hueOf(r, g, b) {
  const max = Math.max(r, g, b);
  const min = Math.min(r, g, b);
  if (max === min) return { h: 0, s: 0, v: max };
  const d = max - min;
  let h;
  if (max === r) h = ((g - b) / d) % 6;
  else if (max === g) h = (b - r) / d + 2;
  else h = (r - g) / d + 4;
  return { h: (h * 60 + 360) % 360, s: d / max, v: max / 255 };
}

const CLASS_HUES = [0, 60, 120, 192, 240];

/// The background as the canvas holds it (sRGB bytes).
function backgroundBytes() {
  const hex = BACKGROUND.getHex();
  return [(hex >> 16) & 255, (hex >> 8) & 255, hex & 255];
}

const timings = {};
function mark(name) { timings[name] = Math.round(performance.now()); }

async function main() {
  mark('start');
  const container = el('div', { id: 'view' });
  const panel = el('div', { id: 'panel' });
  document.body.append(panel, container);
  const api = createApi();
  const info = await api.json('/api/scene');
  mark('scene');
  // Large maps are drawn without multisampling: it would cost more than the map itself.
  const items = info.maps.reduce((n, m) => n + m.count, 0);
  const view = createView(container, { antialias: items <= LARGE_MAP });
  mark('webgl');
  panel.append(el('h1', {}, 'Reuleaux'));

  const world = view.scene;
  const layers = { robot: [], ghosts: [], maps: [], tasks: [], scene: [], grid: [view.grid, view.axes] };
  const chainFrame = new THREE.Group();
  chainFrame.name = 'chain base';
  const taskFrame = new THREE.Group();
  taskFrame.name = 'selected task';
  world.add(chainFrame, taskFrame);
  const frames = { chain: chainFrame, task: taskFrame, world };

  // Robot.
  let robot = null;
  if (info.robot) {
    robot = await loadRobot(api, info.robot);
    world.add(robot);
    layers.robot.push(robot);
    stats.links = Object.keys(robot.links).length;
  }
  mark('robot');

  // Tasks.
  const tasks = createTasksLayer(info.tasks);
  // Interactive placement needs the server (not an exported page), a robot and a task.
  const liveMode = Boolean(info.live && !api.embedded && robot && info.tasks.length);
  let live = null;
  world.add(tasks.group);
  layers.tasks.push(tasks.group);
  stats.tasks = info.tasks.length;

  // Scene obstacles.
  let obstacles = null;
  if (info.scene) {
    obstacles = await createSceneObjects(api, info.scene);
    for (const o of obstacles.world) world.add(o);
    for (const o of obstacles.chain) chainFrame.add(o);
    for (const [link, objects] of Object.entries(obstacles.links)) {
      const parent = robot && robot.links[link] ? robot.links[link] : world;
      for (const o of objects) parent.add(o);
    }
    layers.scene.push(...obstacles.world, ...obstacles.chain, ...Object.values(obstacles.links).flat());
  }

  // Maps: forward and capability maps in the chain base frame, inverse maps at the selected task.
  const maps = [];
  for (const m of info.maps) {
    const layer = createMapLayer(m, parseMap(await api.binary(m.url)));
    layer.frame = m.kind === 'inverse_reachability' ? 'task' : m.kind === 'union' || !robot ? 'world' : 'chain';
    frames[layer.frame].add(layer.group);
    layer.group.userData.shown = maps.length === 0;
    layer.group.visible = layer.group.userData.shown;
    layers.maps.push(layer.group);
    maps.push(layer);
    if (m.kind === 'capability') stats.cones += layer.count;
    else if (m.kind === 'union') stats.union += layer.count;
    else stats.spheres += layer.count;
  }

  // Placing live, the union map (where bases can go) is the map to see first.
  const union = maps.find((m) => m.info.kind === 'union');
  if (liveMode && union) {
    for (const m of maps) { m.group.userData.shown = m === union; m.group.visible = m === union; }
    union.state.size = 0.25;  // small, so that the robot and the tasks show through
    union.update();
  }
  // While the camera moves on a slow view, each map draws an even sample of its items
  // (map_layer.js).
  view.onReduce((reduce) => { for (const m of maps) m.setMoving(reduce); });
  mark('maps');
  // Placement: the selected base carries the robot, the others get ghosts.
  const placement = info.placement;
  const bases = placement ? placement.bases : [];
  stats.bases = bases.length;
  const ghosts = [];
  if (robot) {
    bases.forEach((base, i) => {
      const ghost = makeGhost(robot, 0x80c0ff);
      ghost.name = `base ${base.rank}`;
      setMatrix(ghost, poseMatrix(base.root_pose));
      const reached = base.tasks.find((t) => t.reached && t.solution.length);
      if (reached) setJoints(ghost, placement.joint_names, reached.solution);
      world.add(ghost);
      layers.ghosts.push(ghost);
      ghosts[i] = ghost;
    });
  }
  const selection = { base: bases.length ? 0 : -1, task: 0 };
  const basePanel = { list: null, tasks: null };

  const applySelection = () => {
    if (live) {
      for (const g of layers.ghosts) g.visible = layerVisible.ghosts;
      view.requestRender();
      return;
    }
    const base = selection.base >= 0 ? bases[selection.base] : null;
    stats.reached = base ? base.reached : null;
    publish();
    const rootPose = base ? base.root_pose : info.base_pose;
    if (robot) {
      setMatrix(robot, poseMatrix(rootPose));
      const t = base && base.tasks[selection.task];
      if (t && t.solution.length) setJoints(robot, placement.joint_names, t.solution);
      setMatrix(chainFrame, chainBaseMatrix(rootPose, info.robot));
    }
    ghosts.forEach((g, i) => { g.visible = layerVisible.ghosts && i !== selection.base; });
    tasks.setReached(base ? base.tasks.map((t) => t.reached) : null);
    const task = info.tasks[selection.task];
    setMatrix(taskFrame, task ? poseMatrix(task) : new THREE.Matrix4());
    if (basePanel.list) renderBasePanel();
    if (jointInputs) syncJointSliders();
    view.requestRender();
  };

  // ---- panel ----------------------------------------------------------------------------------
  const layerVisible = { robot: true, ghosts: true, maps: true, tasks: true, scene: true, grid: true };
  const layerBody = section(panel, 'Layers');
  for (const name of Object.keys(layers)) {
    if (!layers[name].length) continue;
    checkbox(layerBody, name, true, (on) => {
      layerVisible[name] = on;
      for (const o of layers[name]) o.visible = on && o.userData.shown !== false;
      if (name === 'ghosts') applySelection();
      view.requestRender();
    });
  }

  if (maps.length) {
    const body = section(panel, 'Map');
    let current = maps[0];
    const legendBox = el('div', { class: 'legend' });
    const metaBox = el('div', {});
    const controls = el('div', {});
    const buildControls = () => {
      controls.replaceChildren();
      const s = current.state;
      checkbox(controls, 'show this map', current.group.userData.shown, (on) => {
        current.group.userData.shown = on;
        current.group.visible = on && layerVisible.maps;
        view.requestRender();
      });
      select(controls, 'frame', [['chain', 'robot chain base'], ['task', 'selected task'], ['world', 'world origin']],
        current.frame, (v) => { current.frame = v; frames[v].add(current.group); view.requestRender(); });
      select(controls, 'colours', [['classes', 'five classes'], ['continuous', 'continuous']], s.colorMode,
        (v) => { s.colorMode = v; legend(legendBox, v); current.update(); view.requestRender(); });
      const fmtD = (v) => `${v.toFixed(0)} %`;
      slider(controls, 'D min', { min: 0, max: s.dMax, step: 1, value: s.dMin, format: fmtD },
        (v) => { s.dMin = v; current.update(); view.requestRender(); });
      slider(controls, 'D max', { min: 0, max: s.dMax, step: 1, value: s.dMax, format: fmtD },
        (v) => { s.dMax = v; current.update(); view.requestRender(); });
      const r = current.info.resolution_m;
      ['x', 'y', 'z'].forEach((axis, a) => {
        const lo = current.bounds.min[a];
        const hi = current.bounds.max[a];
        if (!(hi >= lo)) return;
        const opts = { min: lo, max: hi, step: r / 2 || 0.01 };
        slider(controls, `${axis} from`, { ...opts, value: s.clip.min[a], format: (v) => `${v.toFixed(2)} m` },
          (v) => { s.clip.min[a] = v; current.update(); view.requestRender(); });
        slider(controls, `${axis} to`, { ...opts, value: s.clip.max[a], format: (v) => `${v.toFixed(2)} m` },
          (v) => { s.clip.max[a] = v; current.update(); view.requestRender(); });
      });
      slider(controls, 'size', { min: 0.1, max: 2, step: 0.05, value: s.size, format: (v) => `× ${v.toFixed(2)}` },
        (v) => { s.size = v; current.update(); view.requestRender(); });
      const note = el('div', { class: 'note' });
      const showCount = () => {
        note.textContent = `${current.visible.toLocaleString('en')} of ${current.count.toLocaleString('en')} shown`
          + (current.impostors ? ' (large map: sphere sprites)' : '');
      };
      showCount();
      controls.addEventListener('input', showCount);
      controls.append(note);
      legend(legendBox, s.colorMode);
      metadataTable(metaBox, current.info);
    };
    if (maps.length > 1) {
      select(body, 'map', maps.map((m, i) => [i, `${m.info.file} (${m.info.kind.replace('_', ' ')})`]), 0,
        (v) => { current = maps[Number(v)]; buildControls(); });
    }
    body.append(controls);
    section(panel, 'Legend').append(legendBox);
    section(panel, 'Map metadata').append(metaBox);
    buildControls();
  }

  let jointInputs = null;
  const syncJointSliders = () => {
    for (const { name, input, shown } of jointInputs) {
      const v = robot.joints[name].angle;
      input.value = v;
      shown.textContent = Number(v).toFixed(3);
    }
  };
  if (robot) {
    const body = section(panel, `Robot: ${info.robot.name}`);
    body.append(el('div', { class: 'note' }, `chain ${info.robot.base_link} → ${info.robot.tip_link}`));
    for (const line of info.robot.warnings || []) body.append(el('div', { class: 'note warning' }, line));
    jointInputs = [];
    for (const j of movableJoints(robot)) {
      const input = slider(body, j.name, { min: j.lower, max: j.upper, step: (j.upper - j.lower) / 1000 || 0.001,
        value: j.joint.angle }, (v) => { robot.setJointValue(j.name, v); view.requestRender(); });
      jointInputs.push({ name: j.name, input, shown: input.nextSibling });
    }
  }

  const renderBasePanel = () => {
    basePanel.list.replaceChildren();
    bases.forEach((b, i) => {
      const row = el('tr', { class: i === selection.base ? 'selected' : '', onclick: () => {
        selection.base = i;
        const firstReached = b.tasks.findIndex((t) => t.reached);
        if (!(b.tasks[selection.task] && b.tasks[selection.task].reached) && firstReached >= 0) selection.task = firstReached;
        applySelection();
      } }, el('td', {}, String(b.rank)),
      el('td', {}, b.pose.position.map((v) => v.toFixed(2)).join(', ')),
      el('td', {}, `${b.reached}/${b.task_count}`), el('td', {}, b.score === null ? '–' : Number(b.score).toFixed(1)));
      basePanel.list.append(row);
    });
    basePanel.tasks.replaceChildren();
    const base = bases[selection.base];
    if (!base) return;
    base.tasks.forEach((t, i) => {
      const row = el('div', { class: `row task ${t.reached ? 'reached' : 'missed'}${i === selection.task ? ' selected' : ''}`,
        onclick: () => { selection.task = i; applySelection(); } },
      `${t.reached ? '✔' : '✘'} ${t.name}${t.reached ? ` (${t.solution_count} solutions)` : ''}`);
      basePanel.tasks.append(row);
    });
  };
  if (liveMode) {
    live = startLive({ info, view, robot, stats, publish, world, panel, layers, maps, ghosts: ghosts.filter(Boolean),
      tasksLayer: tasks, chainFrame, taskFrame });
  } else if (placement) {
    const body = section(panel, `Placement: ${placement.method}`);
    body.append(el('div', { class: 'note' }, `${bases.length} base(s), ${placement.place === 'root' ? 'robot root' : 'arm base'} placed; click a base`));
    basePanel.list = el('tbody', {});
    body.append(el('table', { class: 'bases' }, el('thead', {}, el('tr', {}, el('th', {}, '#'),
      el('th', {}, 'x, y, z [m]'), el('th', {}, 'reached'), el('th', {}, 'score'))), basePanel.list));
    basePanel.tasks = el('div', { class: 'tasks' });
    body.append(el('div', { class: 'note' }, 'tasks from the selected base (click to pose the arm):'), basePanel.tasks);
  } else if (info.tasks.length) {
    const body = section(panel, 'Tasks');
    info.tasks.forEach((t, i) => body.append(el('div', { class: 'row task', onclick: () => { selection.task = i; applySelection(); } }, t.name)));
  }

  const screenshot = () => {
    view.renderNow();
    return view.renderer.domElement.toDataURL('image/png');
  };
  const tools = section(panel, 'View');
  tools.append(el('button', { onclick: () => {
    const a = el('a', { href: screenshot(), download: 'reuleaux.png' });
    document.body.append(a);
    a.click();
    a.remove();
  } }, 'Screenshot (PNG)'), el('button', { onclick: () => view.frame(sceneBox()) }, 'Fit view'));

  const sceneBox = () => {
    const box = new THREE.Box3();
    for (const name of ['robot', 'ghosts', 'maps', 'tasks', 'scene']) {
      for (const o of layers[name]) if (o.visible) box.expandByObject(o);
    }
    return box;
  };

  mark('panel');
  applySelection();
  view.frame(sceneBox());

  /// Test hooks: colour census of the frame, and pixels drawn by one layer alone.
  const census = () => {
    const { w, h, pixels } = readPixels(view);
    const bg = backgroundBytes();
    const classes = CLASSES.map(() => 0);
    let background = 0;
    let grey = 0;
    let other = 0;
    for (let i = 0; i < w * h * 4; i += 4) {
      const r = pixels[i];
      const g = pixels[i + 1];
      const b = pixels[i + 2];
      if (Math.abs(r - bg[0]) + Math.abs(g - bg[1]) + Math.abs(b - bg[2]) < 12) { ++background; continue; }
      const { h: hue, s, v } = hueOf(r, g, b);
      if (s < 0.15) { ++grey; continue; }
      if (s > 0.6 && v > 0.25) {
        let best = -1;
        CLASS_HUES.forEach((ch, k) => { if (Math.min(Math.abs(hue - ch), 360 - Math.abs(hue - ch)) < 12) best = k; });
        if (best >= 0) { ++classes[best]; continue; }
      }
      ++other;
    }
    return { width: w, height: h, background, grey, classes, other };
  };
  const layerPixels = (name) => {
    const saved = new Map();
    for (const [n, objects] of Object.entries(layers)) for (const o of objects) { saved.set(o, o.visible); o.visible = n === name && o.userData.shown !== false; }
    const { w, h, pixels } = readPixels(view);
    for (const [o, v] of saved) o.visible = v;
    const bg = backgroundBytes();
    let drawn = 0;
    for (let i = 0; i < w * h * 4; i += 4) {
      if (Math.abs(pixels[i] - bg[0]) + Math.abs(pixels[i + 1] - bg[1]) + Math.abs(pixels[i + 2] - bg[2]) >= 12) ++drawn;
    }
    view.renderNow();
    return drawn;
  };
  const frameTimes = (n) => {
    const gl = view.renderer.getContext();
    const one = new Uint8Array(4);
    const times = [];
    for (let i = 0; i < n; ++i) {
      const t0 = performance.now();
      view.renderer.render(view.scene, view.camera);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, one);
      times.push(performance.now() - t0);
    }
    return times;
  };
  Object.assign(window.reuleaux, { census, layerPixels, screenshot, frameTimes, live,
    select: (base, task) => { selection.base = base; selection.task = task ?? selection.task; applySelection(); },
    view, maps });

  // Ready once the first frame with everything in it is drawn.
  view.renderNow();
  mark('first frame');
  stats.timings = timings;
  stats.ready = true;
  stats.readyMs = performance.now();
  publish();
}

window.reuleaux = { stats };
publish();
main().catch((err) => {
  console.error(`viewer: ${err.message}`);
  stats.error = err.message;
  publish();
  document.body.append(el('pre', { class: 'error' }, `viewer: ${err.message}`));
});
