// SPDX-License-Identifier: BSD-3-Clause
// A map as instanced spheres (reachability and inverse maps) or cones (capability maps) coloured
// by D, with a D-range filter, a clipping box (slices along x, y, z) and a size factor. Filtering
// packs the visible items at the front of the instance buffers, so the GPU draws only those.
// Maps of more than LARGE_MAP spheres are drawn as shaded sphere impostors (one point sprite per
// sphere, lit as a sphere in the fragment shader): the same picture at a fraction of the cost.
// While the camera moves on a machine that draws slowly (scene.js), a layer draws at most its
// moving budget of items (MOVING_BUDGET), an even sample of the visible ones (they are packed in
// a fixed shuffled order), and the whole map again as soon as the camera stops: the
// 100,000-sphere maps of real robots stay fluid even with software rendering.

import * as THREE from 'three';
import { colorOf } from './colors.js';

const AXES = ['x', 'y', 'z'];
export const LARGE_MAP = 20000;
/// Items drawn while the camera moves (sphere sprites, instanced spheres or cones).
export const MOVING_BUDGET = { sprites: 15000, instances: 4000 };

/// A fixed pseudo-random order of 0..n-1 (so that any prefix of the packed items is an even
/// sample of them).
function shuffledOrder(n) {
  const order = new Uint32Array(n);
  for (let i = 0; i < n; ++i) order[i] = i;
  let state = 0x9e3779b9;
  for (let i = n - 1; i > 0; --i) {
    state = (Math.imul(state, 1664525) + 1013904223) >>> 0;
    const j = state % (i + 1);
    const t = order[i]; order[i] = order[j]; order[j] = t;
  }
  return order;
}

const IMPOSTOR_VERTEX = `
uniform float radius;
uniform float pixelsPerUnit;
varying vec3 vColor;
void main() {
  vec4 mv = modelViewMatrix * vec4(position, 1.0);
  gl_Position = projectionMatrix * mv;
  gl_PointSize = max(2.0, 2.0 * radius * pixelsPerUnit / -mv.z);
  vColor = color;
}`;

const IMPOSTOR_FRAGMENT = `
varying vec3 vColor;
void main() {
  vec2 p = gl_PointCoord * 2.0 - 1.0;
  float r2 = dot(p, p);
  if (r2 > 1.0) discard;
  vec3 n = vec3(p.x, -p.y, sqrt(1.0 - r2));
  float light = 0.45 + 0.55 * max(dot(n, normalize(vec3(0.35, 0.5, 0.8))), 0.0);
  gl_FragColor = vec4(vColor * light, 1.0);
  #include <colorspace_fragment>
}`;

/// Spheres as point sprites: {object, setCount, write(i, x, y, z, r, color), finish()}.
function impostorSpheres(capacity) {
  const positions = new Float32Array(capacity * 3);
  const colors = new Float32Array(capacity * 3);
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3).setUsage(THREE.DynamicDrawUsage));
  geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3).setUsage(THREE.DynamicDrawUsage));
  const material = new THREE.ShaderMaterial({
    uniforms: { radius: { value: 0.01 }, pixelsPerUnit: { value: 500 } },
    vertexShader: IMPOSTOR_VERTEX, fragmentShader: IMPOSTOR_FRAGMENT, vertexColors: true,
  });
  const points = new THREE.Points(geometry, material);
  points.frustumCulled = false;
  points.onBeforeRender = (renderer, scene, camera) => {
    const size = renderer.getDrawingBufferSize(new THREE.Vector2());
    material.uniforms.pixelsPerUnit.value = size.y / (2 * Math.tan((camera.fov * Math.PI) / 360));
  };
  return {
    object: points,
    write(i, x, y, z, r, color) {
      positions[3 * i] = x; positions[3 * i + 1] = y; positions[3 * i + 2] = z;
      colors[3 * i] = color.r; colors[3 * i + 1] = color.g; colors[3 * i + 2] = color.b;
      material.uniforms.radius.value = r;
    },
    draw(n) { geometry.setDrawRange(0, n); },
    finish(n) {
      geometry.setDrawRange(0, n);
      geometry.attributes.position.needsUpdate = true;
      geometry.attributes.color.needsUpdate = true;
    },
  };
}

export function createMapLayer(info, parsed) {
  const { count, stride, data } = parsed;
  const capability = info.kind === 'capability';
  const group = new THREE.Group();
  group.name = `map ${info.id}`;

  // Spheres: an icosphere of 80 faces is round enough at map scale and cheap for 100k instances.
  const geometry = capability ? new THREE.ConeGeometry(1, 1, 12, 1, false) : new THREE.IcosahedronGeometry(1, 1);
  if (capability) {
    // Apex at the voxel centre, opening along +y (rotated onto the cone axis per instance).
    geometry.translate(0, -0.5, 0);
    geometry.rotateX(Math.PI);
  }
  const impostors = !capability && count > LARGE_MAP ? impostorSpheres(count) : null;
  const material = new THREE.MeshLambertMaterial({ color: 0xffffff });
  const instanced = (g, name) => {
    const m = new THREE.InstancedMesh(g, material, Math.max(count, 1));
    m.name = name;
    m.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
    m.frustumCulled = false;
    group.add(m);
    return m;
  };
  // Capability maps: cones where the voxel is reachable from a cone of directions, spheres where
  // it is reachable from all around.
  const mesh = impostors ? null : instanced(geometry, `map ${info.id} instances`);
  const roundMesh = capability ? instanced(new THREE.IcosahedronGeometry(1, 1), `map ${info.id} spheres`) : null;
  if (impostors) {
    impostors.object.name = `map ${info.id} impostors`;
    group.add(impostors.object);
  }

  const bounds = { min: [Infinity, Infinity, Infinity], max: [-Infinity, -Infinity, -Infinity] };
  for (let i = 0; i < count; ++i) {
    for (let a = 0; a < 3; ++a) {
      const v = data[i * stride + a];
      if (v < bounds.min[a]) bounds.min[a] = v;
      if (v > bounds.max[a]) bounds.max[a] = v;
    }
  }
  const state = {
    colorMode: 'classes',
    dMin: 0,
    dMax: Math.max(100, Math.ceil(info.d_max || 0)),
    clip: { min: bounds.min.slice(), max: bounds.max.slice() },
    size: 0.6,
  };

  const matrix = new THREE.Matrix4();
  const position = new THREE.Vector3();
  const quaternion = new THREE.Quaternion();
  const scale = new THREE.Vector3();
  const axis = new THREE.Vector3();
  const up = new THREE.Vector3(0, 1, 0);
  const color = new THREE.Color();
  let visible = 0;
  let round = 0;
  let drawn = 0;
  let budget = Infinity;
  const order = shuffledOrder(count);

  /// Draws at most `budget` of the packed items (round spheres of a capability map first in
  /// proportion).
  const applyBudget = () => {
    const n = Math.min(visible, budget);
    drawn = n;
    if (impostors) {
      impostors.draw(n);
      return;
    }
    const share = visible > 0 ? n / visible : 0;
    const rounds = Math.round(round * share);
    if (mesh) mesh.count = Math.min(visible - round, n - rounds);
    if (roundMesh) roundMesh.count = rounds;
  };

  const update = () => {
    const r = info.resolution_m * 0.5 * state.size;
    visible = 0;
    round = 0;
    for (let k = 0; k < count; ++k) {
      const o = order[k] * stride;
      const d = data[o + 3];
      if (d < state.dMin || d > state.dMax) continue;
      let inside = true;
      for (let a = 0; a < 3 && inside; ++a) {
        const v = data[o + a];
        inside = v >= state.clip.min[a] - 1e-6 && v <= state.clip.max[a] + 1e-6;
      }
      if (!inside) continue;
      if (impostors) {
        impostors.write(visible, data[o], data[o + 1], data[o + 2], r, colorOf(d, state.colorMode, color));
        ++visible;
        continue;
      }
      position.set(data[o], data[o + 1], data[o + 2]);
      if (capability) {
        axis.set(data[o + 4], data[o + 5], data[o + 6]);
        const halfAngle = data[o + 7];
        if (halfAngle >= Math.PI * 0.999 || axis.lengthSq() === 0) {
          matrix.compose(position, quaternion.identity(), scale.set(r, r, r));
          roundMesh.setMatrixAt(round, matrix);
          roundMesh.setColorAt(round, colorOf(d, state.colorMode, color));
          ++round;
          ++visible;
          continue;
        }
        // Apex at the voxel centre, opening along the axis; wide cones are drawn no wider than
        // their voxel so that neighbours stay visible.
        quaternion.setFromUnitVectors(up, axis.normalize());
        const h = 2 * r;
        const w = Math.min(Math.tan(Math.min(halfAngle, 1.4)) * h, 1.2 * r);
        scale.set(w, h, w);
      } else {
        quaternion.identity();
        scale.set(r, r, r);
      }
      matrix.compose(position, quaternion, scale);
      mesh.setMatrixAt(visible - round, matrix);
      mesh.setColorAt(visible - round, colorOf(d, state.colorMode, color));
      ++visible;
    }
    if (impostors) {
      impostors.finish(visible);
      applyBudget();
      return;
    }
    for (const m of [mesh, roundMesh]) {
      if (!m) continue;
      m.instanceMatrix.needsUpdate = true;
      if (m.instanceColor) m.instanceColor.needsUpdate = true;
    }
    applyBudget();
  };
  update();

  let movingBudget = impostors ? MOVING_BUDGET.sprites : MOVING_BUDGET.instances;
  /// While `moving`, draw at most the moving budget of items; else all.
  const setMoving = (moving) => {
    budget = moving ? movingBudget : Infinity;
    applyBudget();
  };

  return {
    info,
    group,
    mesh,
    impostors: Boolean(impostors),
    count,
    bounds,
    state,
    get visible() { return visible; },
    get drawn() { return drawn; },
    get movingBudget() { return movingBudget; },
    set movingBudget(n) { movingBudget = n; },
    update,
    setMoving,
    axes: AXES,
  };
}
