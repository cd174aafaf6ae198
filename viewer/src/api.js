// SPDX-License-Identifier: BSD-3-Clause
// The client of the viewer's server: GET /api/scene (JSON), /api/map/N (binary), the robot's
// URDF, meshes and their texture images. An exported page carries the same resources in <script id="reuleaux-data">
// and reads them from there instead.

function decodeBase64(text) {
  const bin = atob(text);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
  return bytes.buffer;
}

export function createApi() {
  const embedded = document.getElementById('reuleaux-data');
  if (embedded) {
    const data = JSON.parse(embedded.textContent);
    const get = (path) => {
      const entry = data[path];
      if (!entry) throw new Error(`resource ${path} is not in this page`);
      return decodeBase64(entry.base64);
    };
    return {
      embedded: true,
      // A URL the browser can load by itself (texture images): the resource as a data: URL.
      // (COLLADA 1.5 image references reach the loader with the whitespace around their <ref>.)
      url: (path) => {
        const entry = data[path.trim()];
        return entry ? `data:${entry.type};base64,${entry.base64}` : path;
      },
      binary: async (path) => get(path),
      text: async (path) => new TextDecoder().decode(get(path)),
      json: async (path) => JSON.parse(new TextDecoder().decode(get(path))),
    };
  }
  const fetchOk = async (path) => {
    const response = await fetch(path);
    if (!response.ok) throw new Error(`GET ${path}: ${response.status} ${response.statusText}`);
    return response;
  };
  return {
    embedded: false,
    url: (path) => path,
    binary: async (path) => (await fetchOk(path)).arrayBuffer(),
    text: async (path) => (await fetchOk(path)).text(),
    json: async (path) => (await fetchOk(path)).json(),
  };
}

/// Parses a binary map (see src/viewer/map_encoding.hpp): {count, stride, data: Float32Array}.
export function parseMap(buffer) {
  const header = new DataView(buffer, 0, 16);
  const magic = String.fromCharCode(...new Uint8Array(buffer, 0, 4));
  if (magic !== 'RXMP') throw new Error('not a Reuleaux map (bad magic)');
  const version = header.getUint32(4, true);
  if (version !== 1) throw new Error(`unsupported map format version ${version}`);
  const count = header.getUint32(8, true);
  const stride = header.getUint32(12, true);
  if (buffer.byteLength !== 16 + count * stride * 4) throw new Error('map data truncated');
  return { count, stride, data: new Float32Array(buffer, 16, count * stride) };
}
