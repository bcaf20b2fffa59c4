// uavgent console page: three.js view, command box, decision log, controls, metrics.
// Built into ../../static/console.js by ../build.sh (esbuild); no network at run time.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { CSS2DObject, CSS2DRenderer } from "three/examples/jsm/renderers/CSS2DRenderer.js";

const PALETTE = [0x4e9cff, 0xff9f40, 0x3fd17a, 0xf2545b, 0xb07cff, 0x2ed3d3, 0xffd23f, 0xff6bd5];
const GREY = 0x8a949e;
const TRAIL = 600; // points kept per target
const MAX_ROWS = 3000; // log rows shown at most
const $ = (id) => document.getElementById(id);
const stats = { fps: 0, frames: 0, messages: 0, t: null, webgl: false, errors: [] };
window.__console = stats;

// ---------------------------------------------------------------- scene
const view = $("view");
let renderer = null;
function softwareGL() {
  // software rasterisers (SwiftShader, llvmpipe) lose 3x the frame rate to antialiasing
  try {
    const gl = document.createElement("canvas").getContext("webgl2");
    const info = gl && gl.getExtension("WEBGL_debug_renderer_info");
    const name = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : "";
    stats.gl = name;
    return /swiftshader|llvmpipe|software/i.test(name);
  } catch (err) {
    return true;
  }
}
try {
  const params = new URLSearchParams(location.search);
  const aa = params.has("aa") ? params.get("aa") !== "0" : !softwareGL();
  renderer = new THREE.WebGLRenderer({ antialias: aa, preserveDrawingBuffer: true });
  stats.antialias = aa;
  stats.webgl = true;
} catch (err) {
  $("noview").hidden = false;
  $("noview").textContent = "WebGL is not available in this browser: " + err.message;
}
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x0d1117);
const camera = new THREE.PerspectiveCamera(50, 1, 0.5, 20000);
camera.up.set(0, 0, 1);
camera.position.set(-140, -120, 90);
const labels = new CSS2DRenderer();
labels.domElement.style.position = "absolute";
labels.domElement.style.top = "0";
labels.domElement.style.pointerEvents = "none";
let controls = null;
if (renderer) {
  renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
  view.appendChild(renderer.domElement);
  view.appendChild(labels.domElement);
  controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(-60, 0, 5);
  controls.enableDamping = true;
}
scene.add(new THREE.HemisphereLight(0xffffff, 0x334455, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.4);
sun.position.set(100, -60, 200);
scene.add(sun);
function groundGrid(half, step) {
  // lines of the ground plane z = 0 every `step` metres, every fifth one brighter; made of
  // `step`-long pieces (software rasterisers drop long lines that cross the near plane)
  const minor = [], major = [];
  for (let v = -half, k = 0; v <= half; v += step, k++) {
    const out = k % 5 === 0 ? major : minor;
    for (let u = -half; u < half; u += step) {
      out.push(v, u, 0, v, u + step, 0, u, v, 0, u + step, v, 0);
    }
  }
  const group = new THREE.Group();
  for (const [pts, color] of [[minor, 0x222b35], [major, 0x3a4755]]) {
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.Float32BufferAttribute(pts, 3));
    group.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color })));
  }
  return group;
}
// a 400 m patch of ground grid kept under the view's centre (snapped to 50 m: lines stay put)
const ground = groundGrid(200, 10);
scene.add(ground);
function moveGround(target) {
  ground.position.set(Math.round(target.x / 50) * 50, Math.round(target.y / 50) * 50, 0);
}
stats.ground = ground;
scene.add(new THREE.AxesHelper(10));

function resize() {
  const w = view.clientWidth, h = view.clientHeight;
  camera.aspect = w / Math.max(h, 1);
  camera.updateProjectionMatrix();
  if (renderer) renderer.setSize(w, h);
  labels.setSize(w, h);
}
window.addEventListener("resize", resize);

const world = {
  drones: null, targets: null, targetLabels: [], trails: [], refs: null, edges: null,
  outline: null, cells: null, cellsKey: "", detection: null, n: 0, m: 0,
};
const tmp = new THREE.Object3D();
const tmpColor = new THREE.Color();

function clearWorld() {
  for (const obj of [world.drones, world.targets, world.refs, world.edges, world.outline,
    world.cells, world.detection, ...world.trails.map((t) => t.line)]) {
    if (obj) { scene.remove(obj); obj.geometry?.dispose(); }
  }
  for (const l of world.targetLabels) l.removeFromParent();
  Object.assign(world, { drones: null, targets: null, targetLabels: [], trails: [], refs: null,
    edges: null, outline: null, cells: null, cellsKey: "", detection: null });
  interp.prev = null; interp.cur = null;
}

function buildWorld(hello) {
  clearWorld();
  const n = hello.n_drones, m = hello.targets.length;
  world.n = n; world.m = m;
  const big = n > 300;
  const dGeo = big ? new THREE.OctahedronGeometry(0.7, 0) : new THREE.SphereGeometry(0.7, 14, 10);
  world.drones = new THREE.InstancedMesh(dGeo, new THREE.MeshLambertMaterial(), n);
  world.drones.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
  world.drones.frustumCulled = false;
  for (let i = 0; i < n; i++) world.drones.setColorAt(i, tmpColor.setHex(GREY));
  scene.add(world.drones);
  world.targets = new THREE.InstancedMesh(new THREE.BoxGeometry(4.2, 2.0, 1.5),
    new THREE.MeshLambertMaterial({ color: 0xe8e8e8 }), Math.max(m, 1));
  world.targets.frustumCulled = false;
  world.targets.count = m;
  scene.add(world.targets);
  hello.targets.forEach((name, k) => {
    const div = document.createElement("div");
    div.className = "label";
    const label = hello.target_labels?.[name];
    div.textContent = label ? `${name} (${label})` : name;
    const obj = new CSS2DObject(div);
    scene.add(obj);
    world.targetLabels.push(obj);
    const geo = new THREE.BufferGeometry();
    geo.setAttribute("position", new THREE.BufferAttribute(new Float32Array(TRAIL * 3), 3));
    geo.setDrawRange(0, 0);
    const line = new THREE.Line(geo, new THREE.LineBasicMaterial({
      color: PALETTE[k % PALETTE.length], transparent: true, opacity: 0.7 }));
    line.frustumCulled = false;
    scene.add(line);
    world.trails.push({ line, count: 0, lastT: -Infinity });
  });
  const rGeo = new THREE.BufferGeometry();
  rGeo.setAttribute("position", new THREE.BufferAttribute(new Float32Array(n * 3), 3));
  world.refs = new THREE.Points(rGeo, new THREE.PointsMaterial({ color: 0xffffff, size: 3,
    sizeAttenuation: false, transparent: true, opacity: 0.35 }));
  world.refs.frustumCulled = false;
  scene.add(world.refs);
  const eGeo = new THREE.BufferGeometry();
  eGeo.setAttribute("position", new THREE.BufferAttribute(new Float32Array(6), 3));
  world.edges = new THREE.LineSegments(eGeo, new THREE.LineBasicMaterial({ color: 0x6aa0d8,
    transparent: true, opacity: 0.45 }));
  world.edges.frustumCulled = false;
  world.edges.visible = false;
  scene.add(world.edges);
  fitted = false;
}

function colorOf(label) {
  if (label < 0) return GREY;
  return PALETTE[label % PALETTE.length];
}

// positions are interpolated between the last two frames for smooth motion
const interp = { prev: null, cur: null, at: 0, period: 50 };

function setDrones(pos, alpha) {
  const { prev, cur } = interp;
  const n = Math.min(world.n, cur.drones.length / 3);
  const p0 = prev && prev.drones.length === cur.drones.length ? prev.drones : cur.drones;
  for (let i = 0; i < n; i++) {
    const a = 3 * i;
    tmp.position.set(p0[a] + (pos[a] - p0[a]) * alpha, p0[a + 1] + (pos[a + 1] - p0[a + 1]) * alpha,
      p0[a + 2] + (pos[a + 2] - p0[a + 2]) * alpha);
    tmp.updateMatrix();
    world.drones.setMatrixAt(i, tmp.matrix);
  }
  world.drones.count = n;
  world.drones.instanceMatrix.needsUpdate = true;
  const q = cur.targets, q0 = prev && prev.targets.length === q.length ? prev.targets : q;
  for (let k = 0; k < world.m; k++) {
    const a = 3 * k;
    tmp.position.set(q0[a] + (q[a] - q0[a]) * alpha, q0[a + 1] + (q[a + 1] - q0[a + 1]) * alpha,
      q0[a + 2] + (q[a + 2] - q0[a + 2]) * alpha + 0.75);
    tmp.updateMatrix();
    world.targets.setMatrixAt(k, tmp.matrix);
    world.targetLabels[k].position.set(tmp.position.x, tmp.position.y, tmp.position.z + 3);
  }
  world.targets.instanceMatrix.needsUpdate = true;
}

function applyFrame(f) {
  if (!world.drones) return;
  interp.prev = interp.cur;
  interp.cur = f;
  const now = performance.now();
  if (interp.prev) interp.period = Math.min(Math.max(now - interp.at, 16), 250);
  interp.at = now;
  const failed = new Set(f.failed || []);
  for (let i = 0; i < f.groups.length && i < world.n; i++) {
    world.drones.setColorAt(i, tmpColor.setHex(failed.has(i) ? 0x333333 : colorOf(f.groups[i])));
  }
  if (world.drones.instanceColor) world.drones.instanceColor.needsUpdate = true;
  // trails
  const seek = replay && lastT !== null && f.t < lastT - 1e-6;
  world.trails.forEach((tr, k) => {
    if (seek) tr.count = 0;
    if (replay && replayTrails) { setTrailFromReplay(tr, k, f.t); return; }
    if (f.t - tr.lastT < 0.2 && !seek) return;
    tr.lastT = f.t;
    const arr = tr.line.geometry.attributes.position.array;
    if (tr.count >= TRAIL) { arr.copyWithin(0, 3); tr.count = TRAIL - 1; }
    arr.set([f.targets[3 * k], f.targets[3 * k + 1], f.targets[3 * k + 2] + 0.2], 3 * tr.count);
    tr.count++;
    tr.line.geometry.setDrawRange(0, tr.count);
    tr.line.geometry.attributes.position.needsUpdate = true;
  });
  lastT = f.t;
  // references
  if (f.refs) {
    world.refs.geometry.attributes.position.array.set(f.refs.slice(0, world.n * 3));
    world.refs.geometry.attributes.position.needsUpdate = true;
  }
  world.refs.visible = !!f.refs && $("show-refs").checked;
  // radius graph
  if (f.edges && $("show-graph").checked) {
    const pts = new Float32Array(f.edges.length * 3);
    const node = (j) => (j < world.n ? [f.drones, j] : [f.targets, j - world.n]);
    for (let e = 0; e < f.edges.length; e++) {
      const [arr, idx] = node(f.edges[e]);
      pts[3 * e] = arr[3 * idx]; pts[3 * e + 1] = arr[3 * idx + 1]; pts[3 * e + 2] = arr[3 * idx + 2];
    }
    world.edges.geometry.setAttribute("position", new THREE.BufferAttribute(pts, 3));
    world.edges.visible = true;
  } else {
    world.edges.visible = false;
  }
  applyRegion(f);
  applyDetection(f);
  if (!fitted) fitView(f);
  else if ($("follow").checked) follow(f);
}

function centroid(f) {
  const p = f.drones, n = p.length / 3;
  const c = new THREE.Vector3();
  for (let i = 0; i < n; i++) c.x += p[3 * i], c.y += p[3 * i + 1], c.z += p[3 * i + 2];
  return n ? c.multiplyScalar(1 / n) : c;
}

function follow(f) {
  // keep the swarm's centroid in view: move target and camera together (orbit is kept)
  if (!controls) return;
  const shift = centroid(f).sub(controls.target).multiplyScalar(0.15);
  controls.target.add(shift);
  camera.position.add(shift);
}

function applyRegion(f) {
  const show = $("show-cells").checked;
  if (!f.region) {
    if (world.outline) world.outline.visible = false;
    if (world.cells) world.cells.visible = false;
    return;
  }
  const key = JSON.stringify(f.region.outline) + f.region.cells.length;
  if (key !== world.cellsKey) {
    for (const o of [world.outline, world.cells]) if (o) { scene.remove(o); o.geometry.dispose(); }
    const pts = f.region.outline.map(([x, y]) => new THREE.Vector3(x, y, 0.1));
    world.outline = new THREE.LineLoop(new THREE.BufferGeometry().setFromPoints(pts),
      new THREE.LineBasicMaterial({ color: 0xffd23f }));
    scene.add(world.outline);
    const c = f.region.cells, s = (f.region.cell_size || 1) * 0.92;
    world.cells = null;
    if (c.length) world.cells = new THREE.InstancedMesh(new THREE.PlaneGeometry(s, s),
      new THREE.MeshBasicMaterial({ transparent: true, opacity: 0.28, depthWrite: false }),
      c.length / 2);
    for (let i = 0; i < c.length / 2; i++) {
      tmp.position.set(c[2 * i], c[2 * i + 1], 0.05);
      tmp.updateMatrix();
      world.cells.setMatrixAt(i, tmp.matrix);
      world.cells.setColorAt(i, tmpColor.setHex(0x39424d));
    }
    if (world.cells) scene.add(world.cells);
    world.cellsKey = key;
  }
  if (f.cleared && world.cells) {
    for (let i = 0; i < f.cleared.length; i++) {
      world.cells.setColorAt(i, tmpColor.setHex(f.cleared[i] === "1" ? 0x3fd17a : 0x39424d));
    }
    world.cells.instanceColor.needsUpdate = true;
  }
  world.outline.visible = true;
  if (world.cells) world.cells.visible = show;
}

function applyDetection(f) {
  if (!f.detected) { if (world.detection) world.detection.visible = false; return; }
  if (!world.detection) {
    world.detection = new THREE.Mesh(new THREE.RingGeometry(4, 5.2, 40),
      new THREE.MeshBasicMaterial({ color: 0xff6bd5, side: THREE.DoubleSide }));
    scene.add(world.detection);
  }
  const [x, y] = f.detected.location;
  world.detection.position.set(x, y, 0.3);
  world.detection.visible = true;
}

let fitted = false;
function fitView(f) {
  // the swarm (the targets only when there is no swarm)
  const pts = f.drones.length ? f.drones : f.targets;
  if (!pts.length) return;
  const box = new THREE.Box3();
  for (let i = 0; i < pts.length; i += 3) box.expandByPoint(new THREE.Vector3(pts[i], pts[i + 1], pts[i + 2]));
  const c = box.getCenter(new THREE.Vector3());
  const size = Math.max(box.getSize(new THREE.Vector3()).length(), 40);
  if (controls) controls.target.copy(c);
  camera.position.set(c.x - 0.45 * size, c.y - 0.6 * size, c.z + 0.5 * size);
  camera.lookAt(c);
  fitted = true;
}
$("fit").onclick = () => { fitted = false; if (interp.cur) fitView(interp.cur); };

let fpsFrames = 0, fpsStart = performance.now();
const ema = (avg, x) => (avg === undefined ? x : 0.9 * avg + 0.1 * x);
function animate() {
  requestAnimationFrame(animate);
  const now = performance.now();
  if (interp.cur && world.drones) {
    const alpha = interp.prev ? Math.min((now - interp.at) / interp.period, 1) : 1;
    setDrones(interp.cur.drones, alpha);
  }
  if (controls) { controls.update(); moveGround(controls.target); }
  if (renderer) { renderer.render(scene, camera); labels.render(scene, camera); }
  stats.drawMs = ema(stats.drawMs, performance.now() - now);
  fpsFrames++;
  if (now - fpsStart >= 1000) {
    stats.fps = Math.round((fpsFrames * 1000) / (now - fpsStart));
    $("fps").textContent = `${stats.fps} fps`;
    fpsFrames = 0; fpsStart = now;
  }
}

// ---------------------------------------------------------------- state and socket
let hello = null, ws = null, replay = false, lastT = null, paused = false;
let replayTrails = null; // replay: the whole target trajectory, sent with hello
let sliderHeld = false;
let nextId = 1;
const sent = new Map(); // command id -> text
let rows = [];

function send(msg) {
  if (ws && ws.readyState === WebSocket.OPEN) ws.send(JSON.stringify(msg));
}

function connect() {
  const proto = location.protocol === "https:" ? "wss" : "ws";
  ws = new WebSocket(`${proto}://${location.host}/ws`);
  ws.onmessage = (ev) => {
    const t0 = performance.now();
    stats.messages++;
    const msg = JSON.parse(ev.data);
    const fn = handlers[msg.type];
    if (fn) fn(msg);
    if (msg.type === "frame") stats.frameMs = ema(stats.frameMs, performance.now() - t0);
  };
  ws.onclose = () => { setStatus("offline"); setTimeout(connect, 1000); };
  ws.onopen = () => setStatus(paused ? "paused" : "live");
}

function setStatus(s) {
  const el = $("status");
  el.textContent = s;
  el.className = "status " + s.split(" ")[0];
}

const handlers = {
  hello(msg) {
    hello = msg;
    replay = msg.mode === "replay";
    document.body.className = replay ? "replay" : "live";
    $("scenario").textContent = `${msg.scenario} · seed ${msg.seed} · ${msg.n_drones} drones` +
      (replay ? " · replay" : "") + (msg.interpreter ? ` · ${msg.interpreter}` : "");
    $("seed").value = msg.seed;
    $("command").disabled = replay;
    $("command").placeholder = replay ? "replay: commands are off"
      : "Type a command and press Enter, e.g. Track car 2 in a circle.";
    replayTrails = replay && msg.target_trajectory ? msg.target_trajectory : null;
    if (replay) { $("slider").max = msg.duration_s; $("slider").step = msg.record_period_s || 0.1; }
    rows = [];
    $("log").replaceChildren();
    lastT = null;
    buildWorld(msg);
    resize();
  },
  frame(f) {
    stats.frames++;
    stats.t = f.t;
    stats.last = f;
    paused = !!f.paused;
    applyFrame(f);
    $("clock").textContent = `t = ${f.t.toFixed(2)} s` + (f.sim_rate !== undefined ? ` · ×${f.sim_rate} real time` : "");
    $("pause").textContent = paused ? "resume" : "pause";
    setStatus(f.ended ? "ended" : paused ? "paused" : "live");
    if (f.speed !== undefined && document.activeElement !== $("speed")) $("speed").value = String(f.speed);
    if (replay && !sliderHeld) { $("slider").value = f.t; $("slider-t").textContent = `${f.t.toFixed(2)} s`; }
    renderMetrics(f);
    if (replay) refilter();
  },
  log(msg) {
    const box = $("log");
    const stick = box.scrollTop + box.clientHeight >= box.scrollHeight - 30;
    for (const e of msg.entries) {
      rows.push(e);
      if (passes(e)) appendRow(e);
    }
    trimLog();
    updateCount();
    if (stick) box.scrollTop = box.scrollHeight;
  },
  result(r) {
    if (!sent.has(r.id)) return;
    showResult(r);
  },
  error(e) {
    stats.errors.push(e.error);
    const box = $("result");
    box.replaceChildren(el("div", "error", "server: " + e.error));
  },
};

// ---------------------------------------------------------------- command box
function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

function marked(text, words) {
  // the command with the words at fault highlighted
  const span = el("span");
  const spans = [];
  const low = text.toLowerCase();
  for (const w of words || []) {
    const at = low.indexOf(String(w).toLowerCase());
    if (at >= 0) spans.push([at, at + String(w).length]);
  }
  spans.sort((a, b) => a[0] - b[0]);
  let i = 0;
  for (const [a, b] of spans) {
    if (a < i) continue;
    span.append(text.slice(i, a), el("mark", null, text.slice(a, b)));
    i = b;
  }
  span.append(text.slice(i));
  return span;
}

function showResult(r) {
  const box = $("result");
  box.replaceChildren();
  const text = sent.get(r.id) || r.text || "";
  if (r.cancelled) { box.append(el("div", "meta", "cancelled")); return; }
  if (r.pending) { box.append(el("div", "meta", r.note || "pending")); return; }
  if (r.ok === false) {
    const d = el("div", "error");
    d.append("cannot interpret: ", el("span", null, r.error));
    box.append(d);
    if (r.words && r.words.length) {
      const w = el("div", "meta");
      w.append("words at fault: ", marked(text, r.words));
      box.append(w);
    }
    box.dataset.state = "error";
    return;
  }
  box.append(el("div", "readback", r.readback));
  const meta = [r.source, r.latency_ms !== undefined ? `${r.latency_ms} ms` : null].filter(Boolean);
  box.append(el("div", "meta", meta.join(" · ")));
  const pre = el("pre", "json", JSON.stringify(r.intent, null, 1));
  box.append(pre);
  if (r.confirm) {
    box.dataset.state = "confirm";
    const yes = el("button", null, "execute");
    yes.dataset.testid = "confirm";
    yes.setAttribute("data-testid", "confirm");
    yes.onclick = () => { send({ type: "confirm", id: r.id }); box.append(el("div", "meta", "sent")); };
    const no = el("button", null, "cancel");
    no.setAttribute("data-testid", "cancel");
    no.onclick = () => send({ type: "cancel", id: r.id });
    box.append(yes, " ", no);
  } else {
    box.dataset.state = "ok";
  }
}

$("command").addEventListener("keydown", (ev) => {
  if (ev.key !== "Enter") return;
  const text = $("command").value.trim();
  if (!text) return;
  const id = `c${nextId++}-${Date.now() % 100000}`;
  sent.set(id, text);
  send({ type: "command", id, text, confirm: $("confirm-mode").checked });
  $("result").replaceChildren(el("div", "meta", "interpreting…"));
  $("result").dataset.state = "waiting";
  $("command").select();
});

// ---------------------------------------------------------------- controls
$("pause").onclick = () => send({ type: paused ? "resume" : "pause" });
$("speed").onchange = () => {
  const v = $("speed").value;
  send({ type: "speed", value: v === "max" ? "max" : Number(v) });
};
$("reset").onclick = () => {
  const s = $("seed").value;
  send({ type: "reset", seed: s === "" ? null : Number(s) });
};
$("show-graph").onchange = () => send({ type: "graph", on: $("show-graph").checked });
$("slider").addEventListener("input", () => {
  sliderHeld = true;
  $("slider-t").textContent = `${Number($("slider").value).toFixed(2)} s`;
  send({ type: "seek", t: Number($("slider").value) });
});
$("slider").addEventListener("change", () => { sliderHeld = false; });

function setTrailFromReplay(tr, k, t) {
  const { times, positions } = replayTrails; // positions[k]: flat xyz per recorded time
  let hi = 0;
  while (hi < times.length && times[hi] <= t + 1e-9) hi++;
  const lo = Math.max(0, hi - TRAIL);
  const arr = tr.line.geometry.attributes.position.array;
  const src = positions[k];
  for (let i = lo; i < hi; i++) {
    const a = 3 * (i - lo);
    arr[a] = src[3 * i]; arr[a + 1] = src[3 * i + 1]; arr[a + 2] = src[3 * i + 2] + 0.2;
  }
  tr.count = hi - lo;
  tr.line.geometry.setDrawRange(0, tr.count);
  tr.line.geometry.attributes.position.needsUpdate = true;
}

// ---------------------------------------------------------------- metrics
function fmt(x, d = 3) { return x === null || x === undefined ? "–" : Number(x).toFixed(d); }
function renderMetrics(f) {
  const m = f.metrics || {};
  const t = el("table");
  const row = (k, v) => { const r = el("tr"); r.append(el("th", null, k), el("td", null, v)); t.append(r); };
  row("mode", m.mode || "–");
  if (m.t !== undefined) row("metrics at", `t = ${fmt(m.t, 2)} s`);
  row("checks / corrections", `${m.checks ?? 0} / ${m.corrections ?? 0}`);
  row("min separation", `${fmt(m.min_separation_m, 2)} m`);
  row("bound ratio (last / worst)", `${fmt(m.bound_ratio)} / ${fmt(m.worst_bound_ratio)}` +
    (m.bound_violations ? ` · ${m.bound_violations} violations` : ""));
  const g = el("table");
  if (m.groups && m.groups.length) {
    const h = el("tr");
    for (const c of ["group", "formation", "drones", "RMSE (m)"]) h.append(el("th", null, c));
    g.append(h);
    m.groups.forEach((gr) => {
      const r = el("tr");
      r.append(el("td", null, gr.targets.join(",") || "-"), el("td", null, gr.formation),
        el("td", null, String(gr.size)), el("td", null, fmt(gr.rmse_m)));
      g.append(r);
    });
  }
  $("metrics").replaceChildren(t, g);
}

// ---------------------------------------------------------------- decision log
function passes(e) {
  const cat = $("log-category").value;
  if (cat && e.category !== cat) return false;
  if (replay && stats.t !== null && e.t > stats.t + 1e-9) return false;
  const q = $("log-filter").value.trim().toLowerCase();
  if (!q) return true;
  return `${e.kind} ${e.source || ""} ${e.summary}`.toLowerCase().includes(q);
}

function appendRow(e) {
  const r = el("div", `row cat-${e.category}` + (e.kind === "command_rejected" ? " rejected" : ""));
  r.dataset.kind = e.kind;
  r.append(el("span", "t", e.t.toFixed(2)), el("span", "k", e.kind));
  const src = [e.source, e.latency_ms !== null && e.latency_ms !== undefined ? `${e.latency_ms} ms` : null]
    .filter(Boolean).join(" · ");
  if (src) r.append(el("span", "s", `[${src}]`));
  r.append(el("span", null, e.summary));
  r.onclick = () => {
    const open = r.querySelector("pre");
    if (open) open.remove(); else r.append(el("pre", null, JSON.stringify(e.data, null, 1)));
  };
  $("log").append(r);
}

function trimLog() {
  const box = $("log");
  while (box.childElementCount > MAX_ROWS) box.firstElementChild.remove();
}

let shown = -1;
function refilter() {
  const n = rows.filter(passes).length;
  if (n === shown && replay) return;
  $("log").replaceChildren();
  for (const e of rows) if (passes(e)) appendRow(e);
  trimLog();
  updateCount();
  $("log").scrollTop = $("log").scrollHeight;
}
function updateCount() {
  shown = $("log").childElementCount;
  $("log-count").textContent = `${shown} / ${rows.length}`;
}
$("log-filter").addEventListener("input", () => { shown = -1; refilter(); });
$("log-category").addEventListener("change", () => { shown = -1; refilter(); });
$("show-refs").onchange = () => { if (world.refs) world.refs.visible = $("show-refs").checked; };
$("show-cells").onchange = () => { if (world.cells) world.cells.visible = $("show-cells").checked; };
$("show-trails").onchange = () => {
  for (const tr of world.trails) tr.line.visible = $("show-trails").checked;
};

resize();
connect();
animate();
