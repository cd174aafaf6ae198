// SPDX-License-Identifier: BSD-3-Clause
// Colours of the reachability index D (percent): the original tool's five classes and a
// continuous scale.

import * as THREE from 'three';

/// The paper's classes, in increasing reachability: [upper bound of D, name, colour].
export const CLASSES = [
  { below: 20, name: 'red', label: 'D < 20', color: new THREE.Color(1.0, 0.0, 0.0) },
  { below: 40, name: 'yellow', label: '20 ≤ D < 40', color: new THREE.Color(1.0, 1.0, 0.0) },
  { below: 60, name: 'green', label: '40 ≤ D < 60', color: new THREE.Color(0.0, 1.0, 0.0) },
  { below: 80, name: 'sky blue', label: '60 ≤ D < 80', color: new THREE.Color(0.0, 0.75, 1.0) },
  { below: Infinity, name: 'blue', label: '80 ≤ D', color: new THREE.Color(0.0, 0.0, 1.0) },
];

export function classOf(d) {
  for (let i = 0; i < CLASSES.length; ++i) if (d < CLASSES[i].below) return i;
  return CLASSES.length - 1;
}

/// Continuous scale from red (D = 0) through yellow, green and cyan to blue (D = 100): hue 0..240.
export function continuousColor(d, target) {
  const t = Math.min(Math.max(d / 100, 0), 1);
  return target.setHSL((240 * t) / 360, 1.0, 0.5);
}

export function colorOf(d, mode, target) {
  if (mode === 'continuous') return continuousColor(d, target);
  return target.copy(CLASSES[classOf(d)].color);
}
