// SPDX-License-Identifier: BSD-3-Clause
// The side panel: layers, map controls (colours, D range, slices, size), legend, map metadata,
// joint sliders, placement bases with their scores and reached tasks, screenshot.

import { CLASSES } from './colors.js';

export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

export function section(panel, title) {
  const body = el('div', { class: 'body' });
  const s = el('details', { class: 'section', open: '' }, el('summary', {}, title), body);
  panel.append(s);
  return body;
}

export function checkbox(parent, text, checked, onChange) {
  const input = el('input', { type: 'checkbox' });
  input.checked = checked;
  input.addEventListener('change', () => onChange(input.checked));
  parent.append(el('label', { class: 'row' }, input, ` ${text}`));
  return input;
}

export function slider(parent, text, { min, max, step, value, format = (v) => v.toFixed(3) }, onInput) {
  const input = el('input', { type: 'range', min, max, step });
  input.value = value;
  const shown = el('span', { class: 'value' }, format(Number(value)));
  input.addEventListener('input', () => {
    shown.textContent = format(Number(input.value));
    onInput(Number(input.value));
  });
  parent.append(el('label', { class: 'slider' }, el('span', { class: 'name' }, text), input, shown));
  return input;
}

export function select(parent, text, options, value, onChange) {
  const s = el('select', {});
  for (const [v, label] of options) {
    const o = el('option', { value: v }, label);
    if (String(v) === String(value)) o.selected = true;
    s.append(o);
  }
  s.addEventListener('change', () => onChange(s.value));
  parent.append(el('label', { class: 'row' }, `${text} `, s));
  return s;
}

export function legend(parent, mode) {
  parent.replaceChildren();
  if (mode === 'continuous') {
    parent.append(el('div', { class: 'scale' }), el('div', { class: 'scale-labels' },
      el('span', {}, 'D = 0'), el('span', {}, '50'), el('span', {}, '100 %')));
    return;
  }
  for (const c of CLASSES) {
    const swatch = el('span', { class: 'swatch' });
    swatch.style.background = `#${c.color.getHexString()}`;
    parent.append(el('div', { class: 'row' }, swatch, ` ${c.name}: ${c.label}`));
  }
}

export function metadataTable(parent, info) {
  const m = info.metadata || {};
  const rows = [
    ['file', info.file], ['kind', info.kind.replace('_', ' ')], ['robot', m.robot_name],
    ['chain', m.base_link && `${m.base_link} → ${m.tip_link}`],
    ['resolution', `${info.resolution_m} m`], ['items', info.count.toLocaleString('en')],
    ['D range', `${info.d_min.toFixed(1)} – ${info.d_max.toFixed(1)} %`],
    ['sampling', m.sampling], ['solver', m.solver], ['collision', m.collision],
    ['region', m.region], ['written by', m.tool_version],
  ];
  const table = el('table', { class: 'meta' });
  for (const [k, v] of rows) {
    if (v === undefined || v === null || v === '') continue;
    table.append(el('tr', {}, el('th', {}, k), el('td', {}, String(v))));
  }
  parent.replaceChildren(table);
}
