// The replay page's script (docs/replay.md): builds the cell from the embedded data and plays it.
// The meat is rest + Σ shape_i q_i per frame (docs/design.md §2.3), evaluated here on the CPU.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

// milliseconds since navigation start at each stage of opening, for tests and tools (window.replay.opening)
const opening = { script: performance.now() };
const D = JSON.parse(document.getElementById('replay-data').textContent);
opening.parsed = performance.now();

// the browser's own decoder where it has one (2025 on), else atob
const bytes = (b64) =>
  (Uint8Array.fromBase64 ? Uint8Array.fromBase64(b64) : Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))).buffer;
const f32 = (b64) => new Float32Array(bytes(b64));
const u32 = (b64) => new Uint32Array(bytes(b64));
const u8 = (b64) => new Uint8Array(bytes(b64));

const times = f32(D.times);
const frames = times.length;
const view = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
view.appendChild(renderer.domElement);
opening.context = performance.now();
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf4f4f2);
const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 20);
camera.up.set(0, 0, 1);
camera.position.set(1.35, -0.4, 1.2);
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.set(0.42, 0.22, 0.36);
controls.update();
scene.add(new THREE.HemisphereLight(0xffffff, 0x8a7f70, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.8);
sun.position.set(1, -1, 2);
scene.add(sun);

const cube = new THREE.BoxGeometry(1, 1, 1);
function solid(s) {
  const m = new THREE.Mesh(cube, new THREE.MeshStandardMaterial({ color: new THREE.Color(...s.color), roughness: 0.7 }));
  m.position.set(...s.translation);
  m.quaternion.set(...s.rotation);
  m.scale.set(...s.size);
  return m;
}
D.fixed.forEach((s) => scene.add(solid(s)));

const arms = D.arms.map((a) => {
  const bodies = a.solids.map((list) => {
    const g = new THREE.Group();
    list.forEach((s) => g.add(solid(s)));
    scene.add(g);
    return g;
  });
  return { bodies, poses: f32(a.poses), tool: f32(a.tool) };
});

const muscles = D.muscles.map((m) => {
  const rest = f32(m.rest);
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(rest), 3));
  geometry.setIndex(new THREE.BufferAttribute(u32(m.triangles), 1));
  const color = m.name === 'A' ? 0xb0303a : 0xc8505a;
  // see-through, so that the links, the knife and the guide line inside the block show
  const material = new THREE.MeshStandardMaterial({ color, roughness: 0.6, side: THREE.DoubleSide, transparent: true,
    opacity: 0.7, depthWrite: false });
  const mesh = new THREE.Mesh(geometry, material);
  scene.add(mesh);
  return { name: m.name, rest, shapes: f32(m.shapes), q: f32(m.q), modes: m.modes, kept: m.kept, geometry };
});

const nLinks = D.links.count;
const linkMid = f32(D.links.midpoints);
const linkIntact = u8(D.links.intact);
const linkGeometry = new THREE.SphereGeometry(0.003, 8, 6);
const linkMaterial = new THREE.MeshStandardMaterial({ color: 0xf0e070 });
const links = Array.from({ length: nLinks }, () => {
  const m = new THREE.Mesh(linkGeometry, linkMaterial);
  scene.add(m);
  return m;
});

const knife = f32(D.knife), target = f32(D.target), guide = f32(D.guide), force = f32(D.force);
const passage = f32(D.passage), phase = f32(D.phase), intactCount = f32(D.links_intact);

function line(color, points) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * points), 3));
  const l = new THREE.Line(g, new THREE.LineBasicMaterial({ color }));
  l.frustumCulled = false;
  scene.add(l);
  return l;
}
// the planned knife path of each passage: the controller's target over the frames of that passage
const pathOf = new Map();
for (let f = 0; f < frames; f++) {
  const p = passage[f];
  if (!pathOf.has(p)) pathOf.set(p, []);
  pathOf.get(p).push(f);
}
const longest = Math.max(...[...pathOf.values()].map((v) => v.length));
const path = line(0x2a9d3a, longest);
const GUIDE_POINTS = 40;
const guideLine = line(0x1f5fbf, GUIDE_POINTS);
const arrow = new THREE.ArrowHelper(new THREE.Vector3(0, 1, 0), new THREE.Vector3(), 0.1, 0x1f8f8f, 0.02, 0.012);
scene.add(arrow);
// arrow length per newton (m/N): 100 N is drawn 0.1 m long
const ARROW_SCALE = 1e-3;

function deform(m, f) {
  const pos = m.geometry.attributes.position.array;
  pos.set(m.rest);
  const n = m.rest.length;
  for (let i = 0; i < m.modes; i++) {
    const qi = m.q[f * m.modes + i];
    if (qi === 0) continue;
    const s = m.shapes.subarray(i * n, (i + 1) * n);
    for (let j = 0; j < n; j++) pos[j] += qi * s[j];
  }
  m.geometry.attributes.position.needsUpdate = true;
  m.geometry.computeVertexNormals();
  m.geometry.computeBoundingSphere();
}

function showPath(f) {
  const list = pathOf.get(passage[f]) || [];
  const a = path.geometry.attributes.position;
  list.forEach((g, i) => a.setXYZ(i, target[3 * g], target[3 * g + 1], target[3 * g + 2]));
  path.geometry.setDrawRange(0, list.length);
  a.needsUpdate = true;
  const [a0, a1, a2] = guide.subarray(3 * f, 3 * f + 3);
  guideLine.visible = a0 !== 0 || a1 !== 0 || a2 !== 0;
  const g = guideLine.geometry.attributes.position;
  for (let i = 0; i < GUIDE_POINTS; i++) {
    const x = D.guide_x[0] + (D.guide_x[1] - D.guide_x[0]) * i / (GUIDE_POINTS - 1);
    g.setXYZ(i, x, a2 * x * x + a1 * x + a0, target[3 * f + 2]);
  }
  g.needsUpdate = true;
}

const overlay = document.getElementById('overlay');
let current = -1;
function show(f) {
  f = Math.max(0, Math.min(frames - 1, f | 0));
  current = f;
  arms.forEach((a) => a.bodies.forEach((g, b) => {
    const o = (f * a.bodies.length + b) * 7;
    g.position.set(a.poses[o], a.poses[o + 1], a.poses[o + 2]);
    g.quaternion.set(a.poses[o + 3], a.poses[o + 4], a.poses[o + 5], a.poses[o + 6]);
  }));
  muscles.forEach((m) => deform(m, f));
  links.forEach((l, k) => {
    const o = 3 * (f * nLinks + k);
    l.position.set(linkMid[o], linkMid[o + 1], linkMid[o + 2]);
    l.visible = linkIntact[f * nLinks + k] !== 0;
  });
  showPath(f);
  const fv = new THREE.Vector3(force[3 * f], force[3 * f + 1], force[3 * f + 2]);
  const tool = arms[1].tool.subarray(3 * f, 3 * f + 3);
  arrow.position.set(tool[0], tool[1], tool[2]);
  arrow.visible = fv.length() > 1e-3;
  if (arrow.visible) {
    arrow.setDirection(fv.clone().normalize());
    arrow.setLength(Math.max(fv.length() * ARROW_SCALE, 0.03), 0.02, 0.012);
  }
  overlay.textContent =
    `t ${times[f].toFixed(2)} s\npassage ${passage[f]}   phase ${D.phase_names[phase[f]] ?? phase[f]}\n` +
    `pull force ${fv.length().toFixed(1)} N\nlinks intact ${intactCount[f]} / ${nLinks}`;
  slider.value = f;
}

const slider = document.getElementById('time');
slider.max = frames - 1;
const playButton = document.getElementById('play');
const speed = document.getElementById('speed');
let playing = true, simTime = 0, last = null;
const stats = { rendered: 0, since: performance.now() };
playButton.onclick = () => { playing = !playing; playButton.textContent = playing ? 'pause' : 'play'; last = null; };
slider.oninput = () => { simTime = times[slider.value] - times[0]; show(+slider.value); };

function resize() {
  const w = view.clientWidth, h = view.clientHeight;
  renderer.setSize(w, h);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);
resize();

function tick(now) {
  if (playing) {
    if (last !== null) simTime += (now - last) / 1000 * Number(speed.value);
    if (simTime > times[frames - 1] - times[0]) simTime = 0;
    show(Math.round(simTime * D.fps));
  }
  last = now;
  controls.update();
  renderer.render(scene, camera);
  stats.rendered++;
  opening.firstFrame ??= performance.now();
  requestAnimationFrame(tick);
}
opening.built = performance.now();
show(0);
requestAnimationFrame(tick);

// For tests and tools: seek a frame, read the drawn surface, the rendering rate.
window.replay = {
  frames,
  fps: D.fps,
  seek(f) { playing = false; playButton.textContent = 'play'; simTime = times[f] - times[0]; show(f); renderer.render(scene, camera); },
  frame: () => current,
  surface: (m) => Array.from(muscles[m].geometry.attributes.position.array),
  kept: (m) => muscles[m].kept,
  state: (f) => ({ t: times[f], passage: passage[f], phase: phase[f], linksIntact: intactCount[f] }),
  // a world point's position on the canvas, as a fraction of its width and height
  project(p) { const v = new THREE.Vector3(...p).project(camera); return [(v.x + 1) / 2, (1 - v.y) / 2]; },
  play() { playing = true; playButton.textContent = 'pause'; last = null; },
  renderRate() { const r = stats.rendered / ((performance.now() - stats.since) / 1000); stats.rendered = 0; stats.since = performance.now(); return r; },
  opening,
  ready: true,
};
