// SPDX-License-Identifier: BSD-3-Clause
// The robot from its URDF (urdf-loader) with its visual meshes (STL, COLLADA with its textures,
// OBJ) fetched from the server under the URLs it chose; joint positions; ghost copies at other
// bases.

import * as THREE from 'three';
import URDFLoader from 'urdf-loader';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import { ColladaLoader } from 'three/examples/jsm/loaders/ColladaLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { applyPose, poseMatrix } from './scene.js';

function parseMesh(path, buffer, material, manager) {
  const ext = path.slice(path.lastIndexOf('.')).toLowerCase();
  if (ext === '.stl') {
    const geometry = new STLLoader().parse(buffer);
    geometry.computeVertexNormals();
    return new THREE.Mesh(geometry, material);
  }
  const text = new TextDecoder().decode(buffer);
  if (ext === '.dae') {
    // The server wrote its own URLs for the images into the document; they load through
    // `manager`, which also tells when they are in.
    const collada = new ColladaLoader(manager).parse(text, '');
    return collada.scene;
  }
  if (ext === '.obj') {
    const object = new OBJLoader().parse(text);
    object.traverse((c) => { if (c.isMesh) c.material = material; });
    return object;
  }
  throw new Error(`no loader for mesh ${path}`);
}

/// Texture images load through this manager: from the server, or from the page's own data
/// when it was exported. `idle()` resolves once every image started so far has loaded (or
/// failed, with a console warning).
function textureManager(api) {
  const manager = new THREE.LoadingManager();
  manager.setURLModifier((url) => api.url(url));
  let loading = false;
  let waiting = [];
  manager.onStart = () => { loading = true; };
  manager.onLoad = () => {
    loading = false;
    for (const resolve of waiting) resolve();
    waiting = [];
  };
  manager.onError = (url) => console.warn(`texture ${url.slice(0, 80)} did not load`);
  manager.idle = () => (loading ? new Promise((resolve) => waiting.push(resolve)) : Promise.resolve());
  return manager;
}

/// Loads the robot; resolves when every mesh and texture is in.
export async function loadRobot(api, info) {
  const urdf = await api.text(info.urdf);
  const pending = [];
  const textures = textureManager(api);
  const loader = new URDFLoader();
  loader.parseCollision = false;
  loader.loadMeshCb = (path, manager, material, done) => {
    pending.push(api.binary(path).then((buffer) => done(parseMesh(path, buffer, material, textures)))
      .catch((err) => { console.error(`mesh ${path}: ${err.message}`); done(null, err); }));
  };
  const robot = loader.parse(urdf);
  await Promise.all(pending);
  await textures.idle();
  for (const line of info.warnings || []) console.warn(line);
  robot.name = info.name;
  for (const [name, q] of Object.entries(info.initial_joints || {})) {
    robot.setJointValue(name, q);
  }
  return robot;
}

/// The movable joints of the robot: [{name, joint, lower, upper}].
export function movableJoints(robot) {
  const out = [];
  for (const [name, joint] of Object.entries(robot.joints)) {
    if (joint.jointType === 'fixed' || joint.mimicJoint || joint.jointType === 'floating'
      || joint.jointType === 'planar') continue;
    const continuous = joint.jointType === 'continuous';
    const lower = continuous ? -Math.PI : Number(joint.limit.lower);
    const upper = continuous ? Math.PI : Number(joint.limit.upper);
    out.push({ name, joint, lower, upper, prismatic: joint.jointType === 'prismatic' });
  }
  return out;
}

/// A translucent copy of the robot (a placement base other than the selected one).
export function makeGhost(robot, tint) {
  const ghost = robot.clone();
  const material = new THREE.MeshLambertMaterial({ color: tint, transparent: true, opacity: 0.35,
    depthWrite: false });
  ghost.traverse((c) => { if (c.isMesh) c.material = material; });
  return ghost;
}

/// Sets joint values by name: names[i] = values[i].
export function setJoints(robot, names, values) {
  for (let i = 0; i < names.length && i < values.length; ++i) {
    if (robot.joints[names[i]]) robot.setJointValue(names[i], values[i]);
  }
}

/// The pose of the chain base in the world, as a Matrix4, for a robot placed at `rootPose`.
export function chainBaseMatrix(rootPose, info) {
  return poseMatrix(rootPose).multiply(poseMatrix(info.T_root_chainbase));
}

export { applyPose };
