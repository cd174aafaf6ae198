// SPDX-License-Identifier: BSD-3-Clause
// The 3D view: renderer, z-up camera with orbit controls (as RViz), lights, floor grid and world
// axes. Renders on demand: call requestRender() after a change. While the camera moves on a
// machine that draws slowly (frames further apart than SLOW_FRAME_MS, e.g. software rendering),
// it asks its listeners to draw less, and for everything again MOVING_SETTLE_MS after the last
// move.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

export const BACKGROUND = new THREE.Color(0x303030);
/// The camera counts as moving until this long after its last change (a drag, a wheel step).
export const MOVING_SETTLE_MS = 250;
/// Frames drawn further apart than this while the camera moves (under 25 per second) make the
/// view slow: from then on it asks for less to be drawn while the camera moves.
export const SLOW_FRAME_MS = 40;

/// `antialias`: multisampling, which multiplies the fill cost of software rendering.
export function createView(container, { antialias = true } = {}) {
  THREE.Object3D.DEFAULT_UP.set(0, 0, 1);
  const renderer = new THREE.WebGLRenderer({ antialias, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(BACKGROUND, 1);
  container.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(50, 1, 0.01, 200);
  camera.up.set(0, 0, 1);
  camera.position.set(2.5, -2.5, 2.0);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(0, 0, 0.4);

  scene.add(new THREE.HemisphereLight(0xffffff, 0x606060, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(3, -2, 5);
  scene.add(sun);
  const back = new THREE.DirectionalLight(0xffffff, 0.6);
  back.position.set(-3, 2, 2);
  scene.add(back);

  const grid = new THREE.GridHelper(10, 40, 0x8a8a8a, 0x505050);
  grid.rotation.x = Math.PI / 2;
  grid.name = 'grid';
  scene.add(grid);
  const axes = new THREE.AxesHelper(0.3);
  axes.name = 'world axes';
  scene.add(axes);

  let pending = false;
  const listeners = [];
  const reduceListeners = [];
  let moving = false;
  let slow = false;
  let reduced = false;
  let lastFrameAt = null;
  let settle = null;
  // Listeners draw less while the camera moves on a slow view.
  const updateReduced = () => {
    const value = moving && slow;
    if (value === reduced) return;
    reduced = value;
    for (const f of reduceListeners) f(reduced);
  };
  const renderNow = () => {
    pending = false;
    const now = performance.now();
    if (moving && !slow && lastFrameAt !== null && now - lastFrameAt > SLOW_FRAME_MS) {
      slow = true;
      updateReduced();
    }
    lastFrameAt = moving ? now : null;
    renderer.render(scene, camera);
    for (const f of listeners) f();
  };
  const requestRender = () => {
    if (!pending) {
      pending = true;
      requestAnimationFrame(renderNow);
    }
  };
  const setMoving = (value) => {
    if (value === moving) return;
    moving = value;
    if (!moving) lastFrameAt = null;
    updateReduced();
    requestRender();
  };
  let framing = false;
  controls.addEventListener('change', () => {
    if (framing) {
      requestRender();
      return;
    }
    setMoving(true);
    clearTimeout(settle);
    settle = setTimeout(() => setMoving(false), MOVING_SETTLE_MS);
    requestRender();
  });

  const resize = () => {
    const w = container.clientWidth || 800;
    const h = container.clientHeight || 600;
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = '100%';
    renderer.domElement.style.height = '100%';
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    requestRender();
  };
  window.addEventListener('resize', resize);
  resize();

  /// Points the camera at `box` (a THREE.Box3) from the current viewing direction.
  const frame = (box) => {
    if (box.isEmpty()) return;
    const centre = box.getCenter(new THREE.Vector3());
    const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 0.2);
    const direction = new THREE.Vector3(1, -1, 0.8).normalize();
    const distance = (0.85 * radius) / Math.sin((camera.fov * Math.PI) / 360);
    controls.target.copy(centre);
    camera.position.copy(centre).addScaledVector(direction, distance);
    camera.near = Math.max(distance / 1000, 0.001);
    camera.far = distance * 20;
    camera.updateProjectionMatrix();
    framing = true;
    controls.update();
    framing = false;
    requestRender();
  };

  return { renderer, scene, camera, controls, grid, axes, requestRender, renderNow, frame,
    onRender: (f) => listeners.push(f), onReduce: (f) => reduceListeners.push(f),
    get moving() { return moving; },
    get reduced() { return reduced; },
    /// Whether frames came too slowly while the camera moved (settable, e.g. by tests).
    get slow() { return slow; },
    set slow(value) { slow = value; updateReduced(); } };
}

/// A THREE.Matrix4 from a scene JSON pose {position, orientation_xyzw}.
export function poseMatrix(pose) {
  const [x, y, z] = pose.position;
  const [qx, qy, qz, qw] = pose.orientation_xyzw;
  return new THREE.Matrix4().compose(new THREE.Vector3(x, y, z),
    new THREE.Quaternion(qx, qy, qz, qw), new THREE.Vector3(1, 1, 1));
}

/// Sets an object's transform from a scene JSON pose.
export function applyPose(object, pose) {
  poseMatrix(pose).decompose(object.position, object.quaternion, object.scale);
  object.updateMatrixWorld(true);
}
