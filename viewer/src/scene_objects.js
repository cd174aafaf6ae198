// SPDX-License-Identifier: BSD-3-Clause
// The scene's obstacles: boxes, cylinders (along z), spheres and meshes, translucent.

import * as THREE from 'three';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { ColladaLoader } from 'three/examples/jsm/loaders/ColladaLoader.js';
import { applyPose } from './scene.js';

async function meshObject(api, url, material) {
  const buffer = await api.binary(url);
  const ext = url.slice(url.lastIndexOf('.')).toLowerCase();
  if (ext === '.stl') return new THREE.Mesh(new STLLoader().parse(buffer), material);
  const text = new TextDecoder().decode(buffer);
  const object = ext === '.dae' ? new ColladaLoader().parse(text, '').scene : new OBJLoader().parse(text);
  object.traverse((c) => { if (c.isMesh) c.material = material; });
  return object;
}

/// Objects by frame: {world: [Object3D], chain: [...] (the chain base frame), links: {name: [...]}}.
export async function createSceneObjects(api, scene) {
  const material = new THREE.MeshLambertMaterial({ color: 0xb08850, transparent: true, opacity: 0.8 });
  const out = { world: [], chain: [], links: {}, count: 0 };
  for (const o of scene.objects) {
    let object;
    const [a, b, c] = o.size;
    if (o.type === 'box') {
      object = new THREE.Mesh(new THREE.BoxGeometry(a, b, c), material);
    } else if (o.type === 'cylinder') {
      const g = new THREE.CylinderGeometry(a, a, b, 32);
      g.rotateX(Math.PI / 2);
      object = new THREE.Mesh(g, material);
    } else if (o.type === 'sphere') {
      object = new THREE.Mesh(new THREE.SphereGeometry(a, 32, 16), material);
    } else {
      const inner = await meshObject(api, o.mesh, material);
      inner.scale.set(...o.scale);
      object = new THREE.Group();
      object.add(inner);
    }
    object.name = `obstacle ${o.name}`;
    applyPose(object, o.pose);
    if (o.frame === 'world') out.world.push(object);
    else if (o.frame === '') out.chain.push(object);
    else (out.links[o.frame] ||= []).push(object);
    ++out.count;
  }
  return out;
}
