// make_population.mjs — lift a population of 3D face meshes (MediaPipe FaceMesh topology, 468 vertices)
// from free photos shipped in Debian packages, into tests/data/population/ (issue 16, part 1).
//
// Dev-time only; CI never runs it; its outputs are committed. Run from this folder:
//   npm ci && node make_population.mjs            (all faces in faces.json)
//   node make_population.mjs --only id1,id2       (a subset, for debugging; csv/SOURCE table not rewritten)
// Needs apt-get (the photos come from Debian .debs fetched with `apt-get download` and unpacked with
// `dpkg -x`, never installed) and the npm packages pinned in package.json. See README.md.
//
// Per face: crop around the face box -> FaceMesh (TF.js graph model of @vladmandic/human, CPU backend)
// -> refine the crop twice on the mesh itself (centred, eye line levelled, 1.5x the landmark extent)
// -> 468 photo points (x, y, z in photo pixels) -> 3D frame X=x, Y=-y, Z=-z -> centre, scale so the
// outer eye corners 33-263 are 90 apart -> UVs from the photo positions in a square texture crop
// -> de-rotate to frontal (own mirror-symmetry plane to x=0, then pitch by a least-squares rotation
// about X onto a symmetric reference made from the built-in astronaut) -> OBJ/MTL/PNG + landmarks.json.

import fs from 'node:fs';
import path from 'node:path';
import os from 'node:os';
import crypto from 'node:crypto';
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

import * as tf from '@tensorflow/tfjs-core';
import '@tensorflow/tfjs-backend-cpu';
import { loadGraphModel } from '@tensorflow/tfjs-converter';
import jpeg from 'jpeg-js';
import { PNG } from 'pngjs';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const REPO = path.resolve(HERE, '..', '..');
const OUT = path.join(REPO, 'tests', 'data', 'population');
const ASTRO = path.join(REPO, 'resources', 'avatars', 'astronaut_face');
const WORK = process.env.POPULATION_WORK || path.join(os.tmpdir(), 'facecloner-population');
const HUMAN = path.join(HERE, 'node_modules', '@vladmandic', 'human');

const MODEL_SIZE = 192;      // FaceMesh input side
const FIRST_CROP = 1.7;      // first crop side = 1.7 x the face box side (as for the astronaut)
const REFINE_CROP = 1.5;     // refined crop side = 1.5 x the landmark extent (levelled frame)
const REFINE_PASSES = 2;
const TEX_SIZE = 256;        // texture PNG side
const TEX_CROP = 1.6;        // texture crop side = 1.6 x the landmark extent in the photo (about 2x a dlib box)
const IOD_TARGET = 90;       // units between the outer eye corners
const MIN_IOD_PX = 28;       // smaller faces are rejected (photo distance 33-263)
const SMALL_IOD_PX = 35;     // below this a face is kept only as 'small' (noted; blurrier texture)
const MIN_FACE_FLAG = 0.9;
const MAX_TURN_DEG = 35;     // |yaw| or |pitch| beyond this is rejected (strong profile)
const EYE_CORNERS = [33, 263];

// ---------------------------------------------------------------- small linear algebra

const sub3 = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot3 = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross3 = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm3 = (a) => Math.sqrt(dot3(a, a));
const matVec = (m, v) => [dot3(m[0], v), dot3(m[1], v), dot3(m[2], v)];
const matMul = (a, b) => a.map((row) => [0, 1, 2].map((j) => row[0] * b[0][j] + row[1] * b[1][j] + row[2] * b[2][j]));
const transpose = (m) => [0, 1, 2].map((i) => [m[0][i], m[1][i], m[2][i]]);
const deg = (r) => (r * 180) / Math.PI;
const rad = (d) => (d * Math.PI) / 180;
const rotX = (t) => [[1, 0, 0], [0, Math.cos(t), -Math.sin(t)], [0, Math.sin(t), Math.cos(t)]];

function mean3(pts, idx = null) {
  const use = idx || pts.map((_, i) => i);
  const m = [0, 0, 0];
  for (const i of use) for (let k = 0; k < 3; k++) m[k] += pts[i][k];
  return m.map((v) => v / use.length);
}

// Eigen-decomposition of a symmetric matrix by cyclic Jacobi rotations. Returns {values, vectors}
// with vectors[k] the k-th eigenvector (unit).
function jacobiEigen(input) {
  const n = input.length;
  const a = input.map((r) => r.slice());
  const v = a.map((_, i) => a.map((__, j) => (i === j ? 1 : 0)));
  for (let sweep = 0; sweep < 100; sweep++) {
    let off = 0;
    for (let i = 0; i < n; i++) for (let j = i + 1; j < n; j++) off += a[i][j] * a[i][j];
    if (off < 1e-22) break;
    for (let p = 0; p < n; p++) {
      for (let q = p + 1; q < n; q++) {
        if (Math.abs(a[p][q]) < 1e-300) continue;
        const theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const t = Math.sign(theta || 1) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
        const c = 1 / Math.sqrt(t * t + 1);
        const s = t * c;
        for (let k = 0; k < n; k++) {
          const akp = a[k][p];
          const akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (let k = 0; k < n; k++) {
          const apk = a[p][k];
          const aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (let k = 0; k < n; k++) {
          const vkp = v[k][p];
          const vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
    }
  }
  return { values: a.map((r, i) => r[i]), vectors: a.map((_, k) => v.map((row) => row[k])) };
}

// Rotation R (proper, 3x3) minimising sum |R a_i - b_i|^2 over the listed indices, both sets taken
// about their own centroids (Horn's closed form with unit quaternions).
function bestRotation(A, B, idx) {
  const ca = mean3(A, idx);
  const cb = mean3(B, idx);
  const S = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
  for (const i of idx) {
    const a = sub3(A[i], ca);
    const b = sub3(B[i], cb);
    for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) S[r][c] += a[r] * b[c];
  }
  const [[xx, xy, xz], [yx, yy, yz], [zx, zy, zz]] = S;
  const N = [
    [xx + yy + zz, yz - zy, zx - xz, xy - yx],
    [yz - zy, xx - yy - zz, xy + yx, zx + xz],
    [zx - xz, xy + yx, -xx + yy - zz, yz + zy],
    [xy - yx, zx + xz, yz + zy, -xx - yy + zz],
  ];
  const { values, vectors } = jacobiEigen(N);
  let best = 0;
  for (let k = 1; k < 4; k++) if (values[k] > values[best]) best = k;
  const [w, x, y, z] = vectors[best];
  return [
    [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
    [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
    [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
  ];
}

// Smallest rotation taking unit vector a onto unit vector b (Rodrigues).
function rotationBetween(a, b) {
  const axis = cross3(a, b);
  const s = norm3(axis);
  const c = dot3(a, b);
  if (s < 1e-12) return [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  const k = axis.map((v) => v / s);
  const K = [[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]];
  const K2 = matMul(K, K);
  return [0, 1, 2].map((i) => [0, 1, 2].map((j) => (i === j ? 1 : 0) + s * K[i][j] + (1 - c) * K2[i][j]));
}

// Euler angles (degrees) of a rotation given in OpenCV camera axes (x right, y down, z forward), in
// the project's convention (poses.csv, core/pose/head_pose.h): H = Ry(yaw) Rx(pitch) Rz(roll);
// positive yaw turns the nose toward the image's left, positive pitch turns it down, positive roll
// turns the image-right side of the head down.
function eulerYXZ(H) {
  return {
    yaw: deg(Math.atan2(H[0][2], H[2][2])),
    pitch: deg(Math.asin(Math.max(-1, Math.min(1, -H[1][2])))),
    roll: deg(Math.atan2(H[1][0], H[1][1])),
  };
}

// ---------------------------------------------------------------- images

function sha256File(file) {
  return crypto.createHash('sha256').update(fs.readFileSync(file)).digest('hex');
}

// An image is { w, h, data: Float32Array RGB 0..255, row-major }.
function readImage(file) {
  const buf = fs.readFileSync(file);
  let w;
  let h;
  let rgba;
  if (/\.png$/i.test(file)) {
    const png = PNG.sync.read(buf);
    ({ width: w, height: h } = png);
    rgba = png.data;
  } else {
    const img = jpeg.decode(buf, { useTArray: true, formatAsRGBA: true, maxMemoryUsageInMB: 2048 });
    ({ width: w, height: h } = img);
    rgba = img.data;
  }
  const data = new Float32Array(w * h * 3);
  for (let i = 0; i < w * h; i++) for (let c = 0; c < 3; c++) data[i * 3 + c] = rgba[i * 4 + c];
  return { w, h, data };
}

// Rotate clockwise by 0/90/180/270 degrees (kphotoalbum's index.xml 'angle').
function rotateClockwise(img, angle) {
  if (!angle) return img;
  const { w, h, data } = img;
  const W = angle === 180 ? w : h;
  const H = angle === 180 ? h : w;
  const out = new Float32Array(W * H * 3);
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      let sx;
      let sy;
      if (angle === 90) { sx = y; sy = h - 1 - x; } else if (angle === 180) { sx = w - 1 - x; sy = h - 1 - y; } else { sx = w - 1 - y; sy = x; }
      for (let c = 0; c < 3; c++) out[(y * W + x) * 3 + c] = data[(sy * w + sx) * 3 + c];
    }
  }
  return { w: W, h: H, data: out };
}

// Bilinear sample at continuous coordinates (pixel i covers [i, i+1), its centre is i + 0.5).
// border 'zero' gives black outside the photo, 'clamp' repeats the edge.
function sample(img, x, y, border, out) {
  const fx = x - 0.5;
  const fy = y - 0.5;
  const x0 = Math.floor(fx);
  const y0 = Math.floor(fy);
  const ax = fx - x0;
  const ay = fy - y0;
  out[0] = 0; out[1] = 0; out[2] = 0;
  for (let dy = 0; dy < 2; dy++) {
    for (let dx = 0; dx < 2; dx++) {
      let px = x0 + dx;
      let py = y0 + dy;
      const wgt = (dx ? ax : 1 - ax) * (dy ? ay : 1 - ay);
      if (px < 0 || py < 0 || px >= img.w || py >= img.h) {
        if (border === 'zero') continue;
        px = Math.min(img.w - 1, Math.max(0, px));
        py = Math.min(img.h - 1, Math.max(0, py));
      }
      const o = (py * img.w + px) * 3;
      out[0] += wgt * img.data[o];
      out[1] += wgt * img.data[o + 1];
      out[2] += wgt * img.data[o + 2];
    }
  }
}

// Resample a square, possibly rotated, region of the photo to size x size pixels. The output pixel
// (u, v) (continuous) comes from photo point centre + rot(angle) * ((u, v) - size/2) * side/size.
// Each output pixel averages n x n bilinear samples, n ~ the shrink factor, so downscaling does not alias.
function cropSquare(img, centre, side, angle, size, border) {
  const s = side / size;
  const c = Math.cos(angle);
  const sn = Math.sin(angle);
  const n = Math.max(1, Math.min(8, Math.ceil(s)));
  const out = new Float32Array(size * size * 3);
  const px = [0, 0, 0];
  for (let v = 0; v < size; v++) {
    for (let u = 0; u < size; u++) {
      let r = 0;
      let g = 0;
      let b = 0;
      for (let j = 0; j < n; j++) {
        for (let i = 0; i < n; i++) {
          const du = (u + (i + 0.5) / n - size / 2) * s;
          const dv = (v + (j + 0.5) / n - size / 2) * s;
          sample(img, centre[0] + c * du - sn * dv, centre[1] + sn * du + c * dv, border, px);
          r += px[0]; g += px[1]; b += px[2];
        }
      }
      const o = (v * size + u) * 3;
      out[o] = r / (n * n); out[o + 1] = g / (n * n); out[o + 2] = b / (n * n);
    }
  }
  return { w: size, h: size, data: out };
}

function writePng(file, img) {
  const png = new PNG({ width: img.w, height: img.h, colorType: 2, inputColorType: 2, inputHasAlpha: false });
  const buf = Buffer.alloc(img.w * img.h * 3);
  for (let i = 0; i < buf.length; i++) buf[i] = Math.max(0, Math.min(255, Math.round(img.data[i])));
  png.data = buf;
  fs.writeFileSync(file, PNG.sync.write(png, { colorType: 2, inputColorType: 2, inputHasAlpha: false, deflateLevel: 9 }));
}

// ---------------------------------------------------------------- sources

function fetchPackage(name, info) {
  const debs = path.join(WORK, 'debs');
  fs.mkdirSync(debs, { recursive: true });
  fs.chmodSync(debs, 0o777); // apt's sandbox user writes here
  const deb = path.join(debs, info.deb);
  if (!fs.existsSync(deb)) {
    console.log(`apt-get download ${name}=${info.version}`);
    execFileSync('apt-get', ['download', `${name}=${info.version}`], { cwd: debs, stdio: 'inherit' });
  }
  const sum = sha256File(deb);
  if (sum !== info.sha256) throw new Error(`${info.deb}: sha256 ${sum}, expected ${info.sha256}`);
  const dir = path.join(WORK, `x-${name}`);
  if (!fs.existsSync(path.join(dir, '.done'))) {
    fs.mkdirSync(dir, { recursive: true });
    execFileSync('dpkg', ['-x', deb, dir]);
    fs.writeFileSync(path.join(dir, '.done'), '');
  }
  return dir;
}

// Box <index> (file order) of <image> in a dlib imglab XML, as [x, y, w, h].
function dlibBox(xmlText, image, index) {
  const start = xmlText.indexOf(`<image file='${image}'`);
  if (start < 0) throw new Error(`no ${image} in the dlib xml`);
  const end = xmlText.indexOf('</image>', start);
  const boxes = [...xmlText.slice(start, end).matchAll(/<box top='(\d+)' left='(\d+)' width='(\d+)' height='(\d+)'/g)];
  const m = boxes[index];
  if (!m) throw new Error(`${image}: no box ${index}`);
  return [Number(m[2]), Number(m[1]), Number(m[3]), Number(m[4])];
}

// People tags of one photo in kphotoalbum's index.xml: [{name, area}].
function kpaPeople(indexXml, file) {
  const start = indexXml.indexOf(`<image file="${file}"`);
  if (start < 0) throw new Error(`${file} not in index.xml`);
  const end = indexXml.indexOf('</image>', start);
  const block = indexXml.slice(start, end);
  const people = block.match(/<option name="People">([\s\S]*?)<\/option>/);
  if (!people) return [];
  return [...people[1].matchAll(/<value value="([^"]*)"(?: area="([^"]*)")?/g)].map((m) => ({ name: m[1], area: m[2] || '' }));
}

// The numeric array literal that follows `export const NAME...= [` in a TypeScript source.
function tsArray(text, name) {
  const start = text.indexOf(`export const ${name}`);
  const open = text.indexOf('= [', start);
  const close = text.indexOf('];', open);
  return [...text.slice(open + 2, close).matchAll(/-?\d+(?:\.\d+)?(?:e-?\d+)?/g)].map((m) => Number(m[0]));
}

function readObj(file) {
  const v = [];
  const f = [];
  for (const line of fs.readFileSync(file, 'utf8').split('\n')) {
    if (line.startsWith('v ')) v.push(line.split(/\s+/).slice(1, 4).map(Number));
    else if (line.startsWith('f ')) f.push(line.split(/\s+/).slice(1, 4).map((c) => Number(c.split('/')[0]) - 1));
  }
  return { v, f };
}

// ---------------------------------------------------------------- FaceMesh

async function loadFaceMesh() {
  const json = JSON.parse(fs.readFileSync(path.join(HUMAN, 'models', 'facemesh.json'), 'utf8'));
  const bin = fs.readFileSync(path.join(HUMAN, 'models', 'facemesh.bin'));
  const handler = {
    load: async () => ({
      modelTopology: json.modelTopology,
      format: json.format,
      generatedBy: json.generatedBy,
      convertedBy: json.convertedBy,
      signature: json.signature,
      weightSpecs: json.weightsManifest.flatMap((g) => g.weights),
      weightData: bin.buffer.slice(bin.byteOffset, bin.byteOffset + bin.byteLength),
    }),
  };
  return loadGraphModel(handler);
}

// One FaceMesh run on a square crop; returns 468 photo points [x, y, z] (z in photo pixels, smaller =
// nearer) and the face flag.
function runFaceMesh(model, img, centre, side, angle) {
  const crop = cropSquare(img, centre, side, angle, MODEL_SIZE, 'zero');
  const scaled = crop.data.map((v) => v / 255);
  const input = tf.tensor4d(scaled, [1, MODEL_SIZE, MODEL_SIZE, 3]);
  const outputs = model.execute(input);
  input.dispose();
  let mesh = null;
  let flag = null;
  for (const t of outputs) {
    const last = t.shape[t.shape.length - 1];
    if (last === 1404) mesh = t.dataSync();
    else if (last === 1) flag = t.dataSync()[0];
    t.dispose();
  }
  const s = side / MODEL_SIZE;
  const c = Math.cos(angle);
  const sn = Math.sin(angle);
  const pts = [];
  for (let i = 0; i < 468; i++) {
    const du = (mesh[i * 3] - MODEL_SIZE / 2) * s;
    const dv = (mesh[i * 3 + 1] - MODEL_SIZE / 2) * s;
    pts.push([centre[0] + c * du - sn * dv, centre[1] + sn * du + c * dv, mesh[i * 3 + 2] * s]);
  }
  return { pts, flag };
}

// The next crop from the current points: eye line levelled, centred on the landmark box of the
// levelled points, side REFINE_CROP x its larger extent.
function refinedCrop(pts) {
  const [a, b] = EYE_CORNERS.map((i) => pts[i]);
  const angle = Math.atan2(b[1] - a[1], b[0] - a[0]);
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  let minU = Infinity; let maxU = -Infinity; let minV = Infinity; let maxV = -Infinity;
  for (const p of pts) {
    const u = c * p[0] + s * p[1];
    const v = -s * p[0] + c * p[1];
    minU = Math.min(minU, u); maxU = Math.max(maxU, u); minV = Math.min(minV, v); maxV = Math.max(maxV, v);
  }
  const cu = (minU + maxU) / 2;
  const cv = (minV + maxV) / 2;
  return { centre: [c * cu - s * cv, s * cu + c * cv], side: REFINE_CROP * Math.max(maxU - minU, maxV - minV), angle };
}

// ---------------------------------------------------------------- symmetry and frontal pose

// Mirror pairs from MediaPipe's canonical UV layout (symmetric about u = 0.5): pair[i] = the vertex
// whose (u, v) is nearest to (1 - u_i, v_i). Midline vertices pair with themselves.
function mirrorPairs(uv) {
  const pair = uv.map(([u, v]) => {
    let best = -1;
    let bestD = Infinity;
    uv.forEach(([u2, v2], j) => {
      const d = (1 - u - u2) ** 2 + (v - v2) ** 2;
      if (d < bestD) { bestD = d; best = j; }
    });
    return best;
  });
  const bad = pair.filter((j, i) => pair[j] !== i).length;
  if (bad) throw new Error(`UV468 mirror pairing is not an involution for ${bad} vertices`);
  return pair;
}

const mirrored = (pts, pair) => pts.map((_, i) => [-pts[pair[i]][0], pts[pair[i]][1], pts[pair[i]][2]]);

// Unit normal of the best mirror plane of pts (through the centroid of idx): the reflection that best
// maps each point onto its mirror partner is H = R * diag(-1, 1, 1), R = bestRotation(mirrored -> pts);
// its -1 eigenvector is the normal. Returned with a positive x component.
function symmetryNormal(pts, pair, idx) {
  const R = bestRotation(mirrored(pts, pair), pts, idx);
  const H = R.map((row) => [-row[0], row[1], row[2]]);
  const Hs = [0, 1, 2].map((i) => [0, 1, 2].map((j) => (H[i][j] + H[j][i]) / 2));
  const { values, vectors } = jacobiEigen(Hs);
  let k = 0;
  for (let j = 1; j < 3; j++) if (values[j] < values[k]) k = j;
  const n = vectors[k];
  return n[0] < 0 ? n.map((x) => -x) : n;
}

// Rotation about X (radians) that best maps pts onto ref over idx (both about their centroids).
function bestPitch(pts, ref, idx) {
  const cp = mean3(pts, idx);
  const cr = mean3(ref, idx);
  let sc = 0;
  let ss = 0;
  for (const i of idx) {
    const y = pts[i][1] - cp[1]; const z = pts[i][2] - cp[2];
    const ry = ref[i][1] - cr[1]; const rz = ref[i][2] - cr[2];
    sc += ry * y + rz * z;
    ss += rz * y - ry * z;
  }
  return Math.atan2(ss, sc);
}

// Residual (relative) of the best 2D scale+shift fit of the orthographic front view (x, y) of pts to
// the canonical UV layout (u, -v), over idx.
function uvFitResidual(pts, uv, idx) {
  const n = idx.length;
  let mx = 0; let my = 0; let mu = 0; let mv = 0;
  for (const i of idx) { mx += pts[i][0]; my += pts[i][1]; mu += uv[i][0]; mv += -uv[i][1]; }
  mx /= n; my /= n; mu /= n; mv /= n;
  let num = 0; let den = 0; let tt = 0;
  for (const i of idx) {
    const x = pts[i][0] - mx; const y = pts[i][1] - my; const u = uv[i][0] - mu; const v = -uv[i][1] - mv;
    num += x * u + y * v; den += x * x + y * y; tt += u * u + v * v;
  }
  const k = num / den;
  let r = 0;
  for (const i of idx) {
    const x = pts[i][0] - mx; const y = pts[i][1] - my; const u = uv[i][0] - mu; const v = -uv[i][1] - mv;
    r += (k * x - u) ** 2 + (k * y - v) ** 2;
  }
  return r / tt;
}

const rotateAll = (R, pts) => pts.map((p) => matVec(R, p));

function centreAndScale(pts) {
  const m = mean3(pts);
  const c = pts.map((p) => sub3(p, m));
  const k = IOD_TARGET / norm3(sub3(c[EYE_CORNERS[0]], c[EYE_CORNERS[1]]));
  return c.map((p) => p.map((x) => x * k));
}

// Frontal frame for pts (centred): own mirror plane onto x = 0, then the pitch that best fits ref
// (rigid upper-face vertices). Returns the rotation applied and the rotated points.
function frontalise(pts, pair, rigid, ref) {
  const n = symmetryNormal(pts, pair, rigid);
  const Q = rotationBetween(n, [1, 0, 0]);
  const q = rotateAll(Q, pts);
  const R = matMul(rotX(bestPitch(q, ref, rigid)), Q);
  return { R, pts: rotateAll(R, pts) };
}

// ---------------------------------------------------------------- checks and measurements

function landmarkChecks(P, L, groups, uv) {
  const x = (i) => P[i][0];
  const y = (i) => P[i][1];
  const increasing = (ids, f) => ids.every((id, k) => k === 0 || f(ids[k - 1]) < f(id));
  const between = (i, a, b) => x(i) > Math.min(x(a), x(b)) && x(i) < Math.max(x(a), x(b));
  const lipGroups = Object.keys(groups).filter((g) => g.startsWith('lips'));
  const lipIdx = [...new Set(lipGroups.flatMap((g) => groups[g]))];
  const midX = (x(13) + x(14)) / 2;
  const nearestMid = (ids) => ids.reduce((b, i) => (Math.abs(x(i) - midX) < Math.abs(x(b) - midX) ? i : b));
  const upperOuter = groups.lipsUpperOuter;
  const lowerOuter = groups.lipsLowerOuter;
  const minY = Math.min(...P.map((p) => p[1]));
  const eyeYs = [33, 133, 362, 263].map(y);
  return {
    'eye x order 33<133<168<362<263': increasing([33, 133, 168, 362, 263], x),
    'right lids 159 above 145, between corners': y(159) > y(145) && between(159, 33, 133) && between(145, 33, 133),
    'left lids 386 above 374, between corners': y(386) > y(374) && between(386, 362, 263) && between(374, 362, 263),
    'brow x order 70<105<107<168<336<334<300': increasing([70, 105, 107, 168, 336, 334, 300], x),
    'brows above upper lids': [70, 105, 107].every((i) => y(i) > y(159)) && [300, 334, 336].every((i) => y(i) > y(386)),
    '61 leftmost / 291 rightmost lip vertex': lipIdx.every((i) => x(61) <= x(i) && x(291) >= x(i)),
    'lip y order 0<13<=14<17': y(0) > y(13) && y(13) >= y(14) && y(14) > y(17),
    '0 = outer upper lip vertex nearest the lip midline (x of 13/14)': nearestMid([...upperOuter]) === 0,
    '17 = outer lower lip vertex nearest the lip midline and lowest': nearestMid([...lowerOuter]) === 17 && lowerOuter.every((i) => y(17) <= y(i)),
    'midline indices 0,1,4,13,14,17,152,168 have canonical u = 0.5': [0, 1, 4, 13, 14, 17, 152, 168].every((i) => Math.abs(uv[i][0] - 0.5) < 1e-3),
    'nose: 4 above 1 above 2, 1 below eyes, above 0': y(4) > y(1) && y(1) > y(2) && eyeYs.every((e) => y(1) < e) && y(1) > y(0),
    '152 lowest vertex': y(152) === minY,
    'right side = image left = -X in OBJ': x(L.eye_outer_corner_right) < 0 && x(L.eye_outer_corner_left) > 0,
  };
}

// Skin tone from the texture: pixels of the triangles whose three vertices lie in the cheek and
// forehead zones of the canonical UV layout; median CIELAB L* and b* -> ITA angle.
function skinTone(tex, uvs, tris, uvCanon) {
  const zone = (i) => {
    const [u, v] = uvCanon[i];
    const d = Math.abs(u - 0.5);
    const cheek = v > 0.45 && v < 0.62 && d > 0.12 && d < 0.3;
    const forehead = v > 0.12 && v < 0.25 && d < 0.15;
    return cheek || forehead;
  };
  const Ls = [];
  const bs = [];
  const lin = (c) => { const s = c / 255; return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4; };
  const f = (t) => (t > 216 / 24389 ? Math.cbrt(t) : (841 / 108) * t + 4 / 29);
  for (const [a, b, c] of tris) {
    if (!zone(a) || !zone(b) || !zone(c)) continue;
    const P = [a, b, c].map((i) => [uvs[i][0] * tex.w, (1 - uvs[i][1]) * tex.h]);
    const x0 = Math.floor(Math.min(...P.map((p) => p[0]))); const x1 = Math.ceil(Math.max(...P.map((p) => p[0])));
    const y0 = Math.floor(Math.min(...P.map((p) => p[1]))); const y1 = Math.ceil(Math.max(...P.map((p) => p[1])));
    const area = (P[1][0] - P[0][0]) * (P[2][1] - P[0][1]) - (P[2][0] - P[0][0]) * (P[1][1] - P[0][1]);
    if (Math.abs(area) < 1e-9) continue;
    for (let py = y0; py <= y1; py++) {
      for (let px = x0; px <= x1; px++) {
        const qx = px + 0.5; const qy = py + 0.5;
        const w0 = ((P[1][0] - qx) * (P[2][1] - qy) - (P[2][0] - qx) * (P[1][1] - qy)) / area;
        const w1 = ((P[2][0] - qx) * (P[0][1] - qy) - (P[0][0] - qx) * (P[2][1] - qy)) / area;
        const w2 = 1 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0 || px < 0 || py < 0 || px >= tex.w || py >= tex.h) continue;
        const o = (py * tex.w + px) * 3;
        const [r, g, bl] = [tex.data[o], tex.data[o + 1], tex.data[o + 2]].map(lin);
        const Y = 0.2126 * r + 0.7152 * g + 0.0722 * bl; // sRGB (D65) -> XYZ; X is not needed for L*, b*
        const Z = (0.0193 * r + 0.1192 * g + 0.9505 * bl) / 1.08883;
        Ls.push(116 * f(Y) - 16);
        bs.push(200 * (f(Y) - f(Z)));
      }
    }
  }
  const median = (a) => { const s = [...a].sort((p, q) => p - q); return s[Math.floor(s.length / 2)]; };
  const L = median(Ls);
  const b = median(bs);
  const ita = deg(Math.atan2(L - 50, b));
  return { L, b, ita, tone: itaClass(ita), pixels: Ls.length };
}

// Individual typology angle -> rough class: light > 41 deg >= medium > 10 deg >= dark.
const itaClass = (ita) => (ita > 41 ? 'light' : ita > 10 ? 'medium' : 'dark');

// ---------------------------------------------------------------- output

const f4 = (x) => x.toFixed(4);
const f6 = (x) => x.toFixed(6);

function writeFace(dir, id, P, uvs, tris, tex, source) {
  fs.mkdirSync(dir, { recursive: true });
  const lines = [
    `# ${id}: 468-vertex face mesh (MediaPipe FaceMesh topology) lifted from ${source}`,
    '# units: millimetre-equivalent (outer eye corners 33-263 = 90); +Y up, face looks toward +Z; de-rotated to frontal',
    `# vertex i (1-based) = MediaPipe landmark i-1; vt = landmark position in the texture crop ${id}.png`,
    `mtllib ${id}.mtl`,
    `o ${id}`,
    'usemtl face',
    ...P.map((p) => `v ${f4(p[0])} ${f4(p[1])} ${f4(p[2])}`),
    ...uvs.map((t) => `vt ${f6(t[0])} ${f6(t[1])}`),
    ...tris.map((t) => `f ${t.map((i) => `${i + 1}/${i + 1}`).join(' ')}`),
  ];
  fs.writeFileSync(path.join(dir, `${id}.obj`), `${lines.join('\n')}\n`);
  fs.writeFileSync(path.join(dir, `${id}.mtl`), [
    `# texture: a square crop of the source photo around the face, ${tex.w}x${tex.h}`,
    'newmtl face', 'Ka 0.200 0.200 0.200', 'Kd 1.000 1.000 1.000', 'Ks 0.000 0.000 0.000', 'd 1.0', 'illum 1',
    `map_Kd ${id}.png`, ''].join('\n'));
  writePng(path.join(dir, `${id}.png`), tex);
}

const csvField = (v) => { const s = String(v); return /[",\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s; };

// Train/test by person. Each person falls in the first class that fits: 1 'open mouth' (any of their
// faces), 2 glasses (any face), 3 apparent sex F, 4 the rest. Within a class, persons are sorted by
// (tone, sha256(person)) and the k-th (0-based) is test when k mod 5 is 1 or 3, else train: about
// 60 % / 40 % in every class, and every class with two or more people is on both sides.
function splitPersons(persons) {
  const cls = (p) => (p.open ? 1 : p.glasses ? 2 : p.sex === 'F' ? 3 : 4);
  const key = (p) => `${p.tone}|${crypto.createHash('sha256').update(p.person).digest('hex')}`;
  const split = {};
  for (const c of [1, 2, 3, 4]) {
    const members = persons.filter((p) => cls(p) === c).sort((a, b) => (key(a) < key(b) ? -1 : key(a) > key(b) ? 1 : 0));
    members.forEach((p, k) => { split[p.person] = (k % 5 === 1 || k % 5 === 3) ? 'test' : 'train'; });
  }
  return split;
}

// ---------------------------------------------------------------- main

async function main() {
  const only = (() => { const k = process.argv.indexOf('--only'); return k > 0 ? new Set(process.argv[k + 1].split(',')) : null; })();
  const cfg = JSON.parse(fs.readFileSync(path.join(HERE, 'faces.json'), 'utf8'));
  const roots = {};
  for (const [name, info] of Object.entries(cfg.packages)) roots[name] = fetchPackage(name, info);

  // Topology tables and the astronaut's landmark file (names, groups).
  const coords = fs.readFileSync(path.join(HUMAN, 'src', 'face', 'facemeshcoords.ts'), 'utf8');
  const triFlat = tsArray(coords, 'TRI468');
  const uvFlat = tsArray(coords, 'UV468');
  if (triFlat.length !== 2640 || uvFlat.length !== 936) throw new Error('unexpected TRI468/UV468 sizes');
  const tris = [];
  for (let k = 0; k < 2640; k += 3) tris.push([triFlat[k], triFlat[k + 1], triFlat[k + 2]]);
  const uvCanon = [];
  for (let k = 0; k < 936; k += 2) uvCanon.push([uvFlat[k], uvFlat[k + 1]]);
  const astroLm = JSON.parse(fs.readFileSync(path.join(ASTRO, 'landmarks.json'), 'utf8'));
  const pair = mirrorPairs(uvCanon);
  // Rigid upper face: both a vertex and its mirror partner above the nose bottom (landmark 2) in the
  // canonical layout (mouth and jaw move with expressions, so they are left out of pose fitting).
  const vNose = uvCanon[2][1];
  const rigid = uvCanon.map((_, i) => i).filter((i) => uvCanon[i][1] <= vNose && uvCanon[pair[i]][1] <= vNose);
  const central = rigid.filter((i) => Math.abs(uvCanon[i][0] - 0.5) < 0.3);

  // Symmetric reference: the astronaut on its own mirror plane, averaged with its mirror image, then
  // pitched so its orthographic front view best matches the canonical UV layout.
  const astroObj = readObj(path.join(ASTRO, 'astronaut_face.obj'));
  if (astroObj.f.length !== tris.length || astroObj.f.some((t, k) => t.join() !== tris[k].join())) throw new Error('TRI468 differs from the astronaut OBJ faces');
  // The checks re-implemented here must agree with what the astronaut's landmarks.json recorded.
  const astroChecks = landmarkChecks(astroObj.v, astroLm.landmarks, astroLm.groups, uvCanon);
  for (const [k, ok] of Object.entries(astroLm.landmarks_verified_on_this_mesh)) {
    if (astroChecks[k] !== ok) throw new Error(`landmark check '${k}' gives ${astroChecks[k]} on the astronaut, its landmarks.json says ${ok}`);
  }
  const astro = centreAndScale(astroObj.v);
  const nA = symmetryNormal(astro, pair, rigid);
  const a1 = rotateAll(rotationBetween(nA, [1, 0, 0]), astro);
  const a1m = mirrored(a1, pair);
  let sym = a1.map((p, i) => [(p[0] + a1m[i][0]) / 2, (p[1] + a1m[i][1]) / 2, (p[2] + a1m[i][2]) / 2]);
  let bestT = 0;
  let bestR = Infinity;
  for (let t = -45; t <= 45; t += 0.05) {
    const r = uvFitResidual(rotateAll(rotX(rad(t)), sym), uvCanon, central);
    if (r < bestR) { bestR = r; bestT = t; }
  }
  sym = centreAndScale(rotateAll(rotX(rad(bestT)), sym));
  console.log(`reference: astronaut mirror normal ${nA.map((v) => v.toFixed(3))}, pitch to canonical UV ${bestT.toFixed(2)} deg (residual ${bestR.toFixed(4)}), rigid ${rigid.length} vertices, self-paired ${pair.filter((j, i) => j === i).length}`);

  tf.setBackend('cpu');
  await tf.ready();
  const model = await loadFaceMesh();

  const kpaIndex = fs.readFileSync(path.join(roots.kphotoalbum, 'usr/share/kphotoalbum/demo/index.xml'), 'utf8');
  const dlibDir = path.join(roots['libdlib19.1'], 'usr/share/doc/libdlib19.1/examples/faces');
  const rows = [];
  const rejected = [];
  for (const photo of cfg.photos) {
    const file = path.join(roots[photo.package], photo.file);
    let kpa = null;
    if (photo.package === 'kphotoalbum') {
      kpa = kpaPeople(kpaIndex, photo.kpa_index);
      if (kpa.some((p) => p.name === 'Jesper')) throw new Error(`${photo.file}: index.xml tags Jesper; forbidden`);
    }
    const img = rotateClockwise(readImage(file), photo.rotate || 0);
    for (const face of photo.faces) {
      if (only && !only.has(face.id)) continue;
      const box = face.dlib
        ? dlibBox(fs.readFileSync(path.join(dlibDir, face.dlib.xml), 'utf8'), path.basename(photo.file), face.dlib.index)
        : face.box;
      const boxSource = face.dlib ? `dlib ${face.dlib.xml} box ${face.dlib.index}` : face.box_source;

      // FaceMesh: first crop on the box, then refine on the mesh.
      let crop = { centre: [box[0] + box[2] / 2, box[1] + box[3] / 2], side: FIRST_CROP * Math.max(box[2], box[3]), angle: 0 };
      let res = runFaceMesh(model, img, crop.centre, crop.side, crop.angle);
      const flags = [res.flag];
      for (let k = 0; k < REFINE_PASSES; k++) {
        crop = refinedCrop(res.pts);
        res = runFaceMesh(model, img, crop.centre, crop.side, crop.angle);
        flags.push(res.flag);
      }
      const photoPts = res.pts;
      const iodPx = Math.hypot(photoPts[33][0] - photoPts[263][0], photoPts[33][1] - photoPts[263][1]);

      // Texture crop (axis-aligned square in the photo) and UVs from the photo positions.
      let minX = Infinity; let maxX = -Infinity; let minY = Infinity; let maxY = -Infinity;
      for (const p of photoPts) { minX = Math.min(minX, p[0]); maxX = Math.max(maxX, p[0]); minY = Math.min(minY, p[1]); maxY = Math.max(maxY, p[1]); }
      const tSide = Math.round(TEX_CROP * Math.max(maxX - minX, maxY - minY));
      const tx0 = Math.round((minX + maxX) / 2 - tSide / 2);
      const ty0 = Math.round((minY + maxY) / 2 - tSide / 2);
      const tex = cropSquare(img, [tx0 + tSide / 2, ty0 + tSide / 2], tSide, 0, TEX_SIZE, 'clamp');
      const uvs = photoPts.map((p) => [(p[0] - tx0) / tSide, 1 - (p[1] - ty0) / tSide]);

      // 3D: X = x, Y = -y, Z = -z; centre, scale, de-rotate.
      const cam = centreAndScale(photoPts.map((p) => [p[0], -p[1], -p[2]]));
      const { R, pts: P } = frontalise(cam, pair, rigid, sym);
      // Head pose in the photo = R^T (frontal -> photo), taken to OpenCV axes by D = diag(1, -1, -1).
      const D = [[1, 0, 0], [0, -1, 0], [0, 0, -1]];
      const pose = eulerYXZ(matMul(D, matMul(transpose(R), D)));

      // Checks on the frontal mesh.
      const e = sub3(P[263], P[33]);
      const eyeRoll = deg(Math.atan2(e[1], e[0]));
      const eyeYaw = deg(Math.atan2(e[2], e[0]));
      const nAfter = symmetryNormal(P, pair, rigid);
      const planeTilt = deg(Math.acos(Math.min(1, nAfter[0])));
      const selfPaired = pair.map((j, i) => i).filter((i) => pair[i] === i);
      const midlineRms = Math.sqrt(selfPaired.reduce((s, i) => s + P[i][0] ** 2, 0) / selfPaired.length);
      const Pm = mirrored(P, pair);
      const asym = Math.sqrt(P.reduce((s, p, i) => s + dot3(sub3(p, Pm[i]), sub3(p, Pm[i])), 0) / P.length) / 2;
      const front = tris.filter(([a, b, c]) => cross3(sub3(P[b], P[a]), sub3(P[c], P[a]))[2] > 0).length;
      const checks = landmarkChecks(P, astroLm.landmarks, astroLm.groups, uvCanon);
      const failed = Object.entries(checks).filter(([, ok]) => !ok).map(([k]) => k);
      const skin = skinTone(tex, uvs, tris, uvCanon);
      const mouthOpen = Math.abs(P[13][1] - P[14][1]) / Math.abs(P[291][0] - P[61][0]);
      let zRank = P.map((p, i) => [p[2], i]).sort((a, b) => b[0] - a[0]);
      const mostForward = zRank[0][1];
      zRank = zRank.findIndex(([, i]) => i === 1) + 1;
      const flag = flags[flags.length - 1];

      const why = [];
      if (iodPx < MIN_IOD_PX) why.push(`inter-ocular ${iodPx.toFixed(1)} px < ${MIN_IOD_PX}`);
      if (flag < MIN_FACE_FLAG) why.push(`face flag ${flag.toFixed(3)} < ${MIN_FACE_FLAG}`);
      if (Math.abs(pose.yaw) > MAX_TURN_DEG || Math.abs(pose.pitch) > MAX_TURN_DEG) why.push(`turned (yaw ${pose.yaw.toFixed(1)}, pitch ${pose.pitch.toFixed(1)})`);
      if (Math.abs(eyeRoll) > 2) why.push(`eye line ${eyeRoll.toFixed(2)} deg after de-rotation`);
      const summary = `${face.id}: flag ${flags.map((v) => v.toFixed(3)).join('/')}, iod ${iodPx.toFixed(1)} px, pose yaw ${pose.yaw.toFixed(1)} pitch ${pose.pitch.toFixed(1)} roll ${pose.roll.toFixed(1)}, eye roll ${eyeRoll.toFixed(2)} yaw ${eyeYaw.toFixed(2)}, plane tilt ${planeTilt.toFixed(2)}, midline |x| ${midlineRms.toFixed(2)}, asym ${asym.toFixed(2)}, front ${front}/880, ITA ${skin.ita.toFixed(1)} ${skin.tone}, mouth ${mouthOpen.toFixed(3)}, checks failed ${failed.length}${why.length ? `  REJECT: ${why.join('; ')}` : ''}`;
      console.log(summary);
      const info = { face, photo, box, boxSource, flag, flags, iodPx, pose, eyeRoll, eyeYaw, planeTilt, midlineRms, asym, front, checks, failed, skin, mouthOpen, mostForward, zRank, kpa, tSide, tx0, ty0, P, uvs, tex };
      if (why.length) { rejected.push({ id: face.id, why }); continue; }
      rows.push(info);
    }
  }

  // Split by person, then write everything.
  // A person's tone for the split: the class of the mean ITA over their faces.
  const persons = [];
  for (const r of rows) {
    if (!persons.some((p) => p.person === r.face.person)) {
      const mine = rows.filter((q) => q.face.person === r.face.person);
      const ita = mine.reduce((s, q) => s + q.skin.ita, 0) / mine.length;
      persons.push({ person: r.face.person, tone: itaClass(ita), sex: r.face.sex, glasses: mine.some((q) => q.face.glasses), open: mine.some((q) => q.face.expression === 'open mouth') });
    }
  }
  const split = splitPersons(persons);
  if (!only) { // a full run owns faces/: drop folders of faces no longer made
    const keep = new Set(rows.map((r) => r.face.id));
    const facesDir = path.join(OUT, 'faces');
    if (fs.existsSync(facesDir)) for (const d of fs.readdirSync(facesDir)) if (!keep.has(d)) fs.rmSync(path.join(facesDir, d), { recursive: true });
  }
  for (const r of rows) {
    const { face, photo } = r;
    const dir = path.join(OUT, 'faces', face.id);
    const pkg = cfg.packages[photo.package];
    writeFace(dir, face.id, r.P, r.uvs, tris, r.tex, `${path.basename(photo.file)} (Debian ${photo.package} ${pkg.version})`);
    const bounds = [0, 1, 2].map((k) => [Math.min(...r.P.map((p) => p[k])), Math.max(...r.P.map((p) => p[k]))]);
    const lm = {
      topology: astroLm.topology,
      index_base: astroLm.index_base,
      obj_vertex_index: astroLm.obj_vertex_index,
      side_convention: astroLm.side_convention,
      landmarks: astroLm.landmarks,
      landmarks_verified_on_this_mesh: r.checks,
      notes: {
        nose_tip: `Index 1 is MediaPipe's noseTip annotation; on this mesh the single most forward (max +Z) vertex is ${r.mostForward}, and 1 is z rank ${r.zRank} of 468.`,
        checks: r.failed.length ? `Failed here: ${r.failed.join('; ')}. The indices stay the same (they are topology-based); only the geometry differs.` : 'All geometric checks pass on this mesh (re-run by scripts/population/make_population.mjs).',
        frontal: `De-rotated to frontal: head pose removed yaw ${r.pose.yaw.toFixed(2)}, pitch ${r.pose.pitch.toFixed(2)}, roll ${r.pose.roll.toFixed(2)} deg (the head's pose in the photo in the poses.csv convention: R = Ry(yaw) Rx(pitch) Rz(roll) about OpenCV camera axes; positive yaw = nose toward image left, positive pitch = nose down, positive roll = image-right side down). After it: eye line 33-263 ${r.eyeRoll.toFixed(2)} deg from horizontal (${r.eyeYaw.toFixed(2)} deg in depth), mirror plane normal ${r.planeTilt.toFixed(2)} deg from +X, RMS |x| of the ${pair.filter((j, i) => j === i).length} midline vertices ${r.midlineRms.toFixed(2)} units, RMS asymmetry ${r.asym.toFixed(2)} units.`,
        bounds: `X ${bounds[0].map((v) => v.toFixed(2)).join('...')}, Y ${bounds[1].map((v) => v.toFixed(2)).join('...')}, Z ${bounds[2].map((v) => v.toFixed(2)).join('...')}; ${r.front} of 880 triangle normals point to +Z.`,
        source: `${photo.package} ${pkg.version}: ${photo.file}${photo.rotate ? ` (rotated ${photo.rotate} deg clockwise as index.xml's angle)` : ''}; face box ${r.box.join(',')} (${r.boxSource}); texture crop x ${r.tx0}, y ${r.ty0}, side ${r.tSide} px -> ${TEX_SIZE}x${TEX_SIZE}.`,
        groups_source: astroLm.notes.groups_source,
        groups_omitted: astroLm.notes.groups_omitted,
      },
      groups: astroLm.groups,
    };
    fs.writeFileSync(path.join(dir, 'landmarks.json'), `${JSON.stringify(lm, null, 1)}\n`);
    r.split = split[face.person];
  }
  if (only) { console.log(`--only: wrote ${rows.length} faces; population.csv not rewritten`); return; }

  const header = 'id,person,source_package,source_file,face_box_x,face_box_y,face_box_w,face_box_h,face_flag,yaw_removed_deg,pitch_removed_deg,roll_removed_deg,iod_px,expression,glasses,skin_tone,split,notes';
  const csv = [header];
  for (const r of rows) {
    const { face, photo } = r;
    const kpaNote = r.kpa ? `index.xml People: ${r.kpa.map((p) => p.name + (p.area ? ` [${p.area}]` : '')).join(' + ')}` : '';
    const notes = [face.notes, r.iodPx < SMALL_IOD_PX ? `small face: inter-ocular ${r.iodPx.toFixed(1)} px < ${SMALL_IOD_PX} (blurrier texture and shape)` : '', `apparent sex ${face.sex}`, `ITA ${r.skin.ita.toFixed(1)} deg`, `mouth open ratio ${r.mouthOpen.toFixed(3)}`,
      `box: ${r.boxSource}`, photo.rotate ? `photo rotated ${photo.rotate} deg clockwise` : '', kpaNote,
      r.failed.length ? `landmark checks failed: ${r.failed.join(' / ')}` : 'landmark checks all pass'].filter(Boolean).join('; ');
    csv.push([face.id, face.person, `${photo.package} ${cfg.packages[photo.package].version}`, photo.file, ...r.box, r.flag.toFixed(4),
      r.pose.yaw.toFixed(2), r.pose.pitch.toFixed(2), r.pose.roll.toFixed(2), r.iodPx.toFixed(1), face.expression, face.glasses ? 'yes' : 'no',
      r.skin.tone, r.split, notes].map(csvField).join(','));
  }
  fs.writeFileSync(path.join(OUT, 'population.csv'), `${csv.join('\n')}\n`);

  // Per-face table in SOURCE.md, between the markers.
  const table = ['| id | person | split | photo | box (x,y,w,h) | flag | yaw / pitch / roll removed | iod px | expression | glasses | skin (ITA) | checks |',
    '|---|---|---|---|---|---|---|---|---|---|---|---|',
    ...rows.map((r) => `| ${r.face.id} | ${r.face.person} | ${r.split} | ${path.basename(r.photo.file)} | ${r.box.join(',')} | ${r.flag.toFixed(3)} | ${r.pose.yaw.toFixed(1)} / ${r.pose.pitch.toFixed(1)} / ${r.pose.roll.toFixed(1)} | ${r.iodPx.toFixed(0)} | ${r.face.expression} | ${r.face.glasses ? 'yes' : 'no'} | ${r.skin.tone} (${r.skin.ita.toFixed(0)}) | ${13 - r.failed.length}/13 |`)].join('\n');
  const rej = rejected.length ? rejected.map((r) => `- ${r.id}: ${r.why.join('; ')}`).join('\n') : '- none';
  const srcFile = path.join(OUT, 'SOURCE.md');
  if (fs.existsSync(srcFile)) {
    let text = fs.readFileSync(srcFile, 'utf8');
    text = text.replace(/<!-- faces:begin -->[\s\S]*<!-- faces:end -->/, `<!-- faces:begin -->\n${table}\n<!-- faces:end -->`);
    text = text.replace(/<!-- rejected:begin -->[\s\S]*<!-- rejected:end -->/, `<!-- rejected:begin -->\n${rej}\n<!-- rejected:end -->`);
    fs.writeFileSync(srcFile, text);
  }
  const nTrain = persons.filter((p) => split[p.person] === 'train').length;
  console.log(`wrote ${rows.length} faces of ${persons.length} people (${nTrain} train / ${persons.length - nTrain} test people); rejected ${rejected.length}`);
}

main().catch((err) => { console.error(err); process.exit(1); });
