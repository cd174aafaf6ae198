// SPDX-License-Identifier: BSD-3-Clause
// Task poses as axis triads (x red, y green, z blue) with their names, and a marker per task
// showing whether the selected base reaches it.

import * as THREE from 'three';
import { applyPose } from './scene.js';

function label(text) {
  const canvas = document.createElement('canvas');
  const ctx = canvas.getContext('2d');
  const font = 'bold 40px sans-serif';
  ctx.font = font;
  canvas.width = Math.ceil(ctx.measureText(text).width) + 16;
  canvas.height = 56;
  ctx.font = font;
  ctx.fillStyle = 'rgba(0,0,0,0.55)';
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.fillStyle = '#ffffff';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, 8, canvas.height / 2);
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, depthTest: false, sizeAttenuation: false }));
  const h = 0.022; // of the view's height
  sprite.scale.set((h * canvas.width) / canvas.height, h, 1);
  sprite.center.set(0, -0.4);
  sprite.renderOrder = 10;
  return sprite;
}

const REACHED = new THREE.Color(0x20d020);
const MISSED = new THREE.Color(0xe02020);
const UNKNOWN = new THREE.Color(0xd0d0d0);

export function createTasksLayer(tasks) {
  const group = new THREE.Group();
  group.name = 'tasks';
  const markers = [];
  const axisLength = 0.08;
  const shaft = new THREE.CylinderGeometry(0.004, 0.004, axisLength, 8);
  shaft.translate(0, axisLength / 2, 0);
  const axisMaterials = [0xff2020, 0x20ff20, 0x2060ff].map((c) => new THREE.MeshBasicMaterial({ color: c }));
  const markerGeometry = new THREE.SphereGeometry(0.012, 16, 12);
  const triads = [];
  const labels = [];
  for (const task of tasks) {
    const triad = new THREE.Group();
    triad.name = `task ${task.name}`;
    const x = new THREE.Mesh(shaft, axisMaterials[0]);
    x.rotation.z = -Math.PI / 2;
    const y = new THREE.Mesh(shaft, axisMaterials[1]);
    const z = new THREE.Mesh(shaft, axisMaterials[2]);
    z.rotation.x = Math.PI / 2;
    const marker = new THREE.Mesh(markerGeometry, new THREE.MeshBasicMaterial({ color: UNKNOWN }));
    triad.add(x, y, z, marker);
    applyPose(triad, task);
    const name = label(task.name);
    name.position.set(...task.position);
    group.add(triad, name);
    markers.push(marker);
    triads.push(triad);
    labels.push(name);
  }
  /// reached[i]: true, false or undefined (no base selected).
  const setReached = (reached) => {
    markers.forEach((m, i) => {
      const r = reached ? reached[i] : undefined;
      m.material.color.copy(r === true ? REACHED : r === false ? MISSED : UNKNOWN);
    });
  };
  /// Moves task i to `pose` ({position, orientation_xyzw}).
  const move = (i, pose) => {
    applyPose(triads[i], pose);
    labels[i].position.set(...pose.position);
  };
  /// Frees the GPU resources (before the layer is replaced).
  const dispose = () => {
    shaft.dispose();
    markerGeometry.dispose();
    for (const m of axisMaterials) m.dispose();
    for (const m of markers) m.material.dispose();
    for (const l of labels) { l.material.map.dispose(); l.material.dispose(); }
  };
  return { group, setReached, move, dispose, triads, count: tasks.length };
}
