// The replay page's viewer (docs/replay.md): reads the run from the JSON of #replay-data, draws it
// with three.js (the global THREE of the inlined bundle), and exposes window.replay for the tests
// and the film strip. Kinematics are computed here in double precision from the stored samples:
// the base pose and q move the URDF's tree exactly as the FMU's loader reads it.
(function () {
  "use strict";
  const errors = [];
  window.addEventListener("error", (e) => errors.push(String(e.message)));
  const D = JSON.parse(document.getElementById("replay-data").textContent);
  const robot = D.robot;

  // ------------------------------------------------------------------ samples
  function decode(s, dtype) {
    const bin = atob(s);
    const u8 = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) u8[i] = bin.charCodeAt(i);
    return dtype === "f64" ? new Float64Array(u8.buffer) : new Float32Array(u8.buffer);
  }
  const C = {};
  for (const [name, ch] of Object.entries(D.channels)) C[name] = { w: ch.width, a: decode(ch.data, ch.dtype) };
  const T = C.t.a;
  const N = T.length;
  const has = (name) => name in C;
  const row = (name, k) => Array.from(C[name].a.subarray(k * C[name].w, (k + 1) * C[name].w));

  function sampleAt(t) {
    // the last sample at or before t (binary search; clamped to the run)
    if (t <= T[0]) return 0;
    if (t >= T[N - 1]) return N - 1;
    let lo = 0, hi = N - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (T[mid] <= t + 1e-9) lo = mid; else hi = mid;
    }
    return lo;
  }

  // ------------------------------------------------------------------ double-precision kinematics
  // Rotations are row-major arrays of 9 numbers; a pose is {R, p}.
  const mul = (A, B) => {
    const C = new Array(9);
    for (let i = 0; i < 3; i++)
      for (let j = 0; j < 3; j++) C[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
    return C;
  };
  const apply = (A, v) => [
    A[0] * v[0] + A[1] * v[1] + A[2] * v[2],
    A[3] * v[0] + A[4] * v[1] + A[5] * v[2],
    A[6] * v[0] + A[7] * v[1] + A[8] * v[2],
  ];
  const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  function rpy(v) {
    const [r, p, y] = v;
    const cr = Math.cos(r), sr = Math.sin(r), cp = Math.cos(p), sp = Math.sin(p), cy = Math.cos(y), sy = Math.sin(y);
    return [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
            sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
            -sp, cp * sr, cp * cr];
  }
  function axisAngle(a, q) {
    const [x, y, z] = a, c = Math.cos(q), s = Math.sin(q), C1 = 1 - c;
    return [c + x * x * C1, x * y * C1 - z * s, x * z * C1 + y * s,
            y * x * C1 + z * s, c + y * y * C1, y * z * C1 - x * s,
            z * x * C1 - y * s, z * y * C1 + x * s, c + z * z * C1];
  }
  function quat(q) {
    // (w, x, y, z), normalized, to a rotation matrix
    const n = Math.hypot(q[0], q[1], q[2], q[3]);
    const [w, x, y, z] = [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
    return [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
            2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
            2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)];
  }
  const jointOrigins = robot.joints.map((j) => rpy(j.rpy));
  /** World poses of every link at sample k: the root link from the base's centre of mass and
   * attitude, then every joint of the tree (those off the chain at q = 0). */
  function fk(k) {
    const Rb = quat(row("base_q", k));
    const q = row("q", k);
    const poses = new Array(robot.links.length);
    poses[robot.root] = { R: Rb, p: sub(row("base_p", k), apply(Rb, robot.base_com)) };
    robot.joints.forEach((j, i) => {
      const P = poses[j.parent];
      let R = mul(P.R, jointOrigins[i]);
      let p = add(apply(P.R, j.xyz), P.p);
      if (j.q >= 0) {
        if (j.type === "prismatic") p = add(p, apply(R, j.axis.map((a) => a * q[j.q])));
        else R = mul(R, axisAngle(j.axis, q[j.q]));
      }
      poses[j.child] = { R, p };
    });
    return poses;
  }

  // ------------------------------------------------------------------ scene
  THREE.Object3D.DEFAULT_UP.set(0, 0, 1);
  const canvas = document.getElementById("view");
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    document.getElementById("readout").textContent = "WebGL is not available in this browser: " + e.message;
    throw e;
  }
  renderer.setPixelRatio(1);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x0d1424);
  scene.add(new THREE.HemisphereLight(0xdfe8ff, 0x2a2a3a, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 2.2);
  sun.position.set(4, -3, 6);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 500);

  function setPose(obj, R, p) {
    obj.matrix.set(R[0], R[1], R[2], p[0], R[3], R[4], R[5], p[1], R[6], R[7], R[8], p[2], 0, 0, 0, 1);
    obj.matrixWorldNeedsUpdate = true;
  }
  function placed(obj, R, p) {
    obj.matrixAutoUpdate = false;
    setPose(obj, R, p);
    return obj;
  }
  const palette = { base: 0xc9a43a, link: [0xd7dce4, 0x8fa3bf], capsule: 0x9aa7b8, target: 0x3f78c0 };
  function material(shape, i) {
    const c = shape.color
      ? new THREE.Color(shape.color[0], shape.color[1], shape.color[2])
      : new THREE.Color(shape.role === "base" ? palette.base : shape.role === "capsule" ? palette.capsule : palette.link[i % 2]);
    const opacity = shape.color ? shape.color[3] : 1;
    return new THREE.MeshLambertMaterial({ color: c, transparent: opacity < 1, opacity });
  }
  function shapeObject(s, i) {
    const m = material(s, i);
    let geo;
    if (s.kind === "box") geo = new THREE.BoxGeometry(s.size[0], s.size[1], s.size[2]);
    else if (s.kind === "sphere") geo = new THREE.SphereGeometry(s.radius, 24, 16);
    else if (s.kind === "cylinder") geo = new THREE.CylinderGeometry(s.radius, s.radius, s.length, 24).rotateX(Math.PI / 2);
    else if (s.kind === "capsule") geo = new THREE.CapsuleGeometry(s.radius, s.length, 6, 16).rotateX(Math.PI / 2);
    else if (s.kind === "segment") {
      const d = new THREE.Vector3(s.b[0] - s.a[0], s.b[1] - s.a[1], s.b[2] - s.a[2]);
      const len = d.length();
      geo = new THREE.CapsuleGeometry(s.radius, Math.max(len, 1e-6), 6, 16);
      const obj = new THREE.Mesh(geo, m);
      if (len > 0) obj.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), d.normalize());
      obj.position.set((s.a[0] + s.b[0]) / 2, (s.a[1] + s.b[1]) / 2, (s.a[2] + s.b[2]) / 2);
      return obj;
    } else if (s.kind === "mesh") {
      geo = new THREE.BufferGeometry();
      geo.setAttribute("position", new THREE.BufferAttribute(decode(s.triangles, "f32"), 3));
      geo.computeVertexNormals();
      m.side = THREE.DoubleSide;
    } else return null;
    const obj = placed(new THREE.Mesh(geo, m), rpy(s.rpy || [0, 0, 0]), s.xyz || [0, 0, 0]);
    if (s.kind === "mesh") {
      const S = s.scale;
      obj.matrix.multiply(new THREE.Matrix4().makeScale(S[0], S[1], S[2]));
    }
    return obj;
  }
  let baseBox = null;
  const drawn = {}; // shapes drawn, by kind (a capsule between joint origins is a "segment")
  const linkObjects = robot.links.map((l, i) => {
    const g = new THREE.Group();
    g.matrixAutoUpdate = false;
    for (const s of l.shapes) {
      const o = shapeObject(s, i);
      if (!o) continue;
      g.add(o);
      drawn[s.kind] = (drawn[s.kind] || 0) + 1;
      if (s.role === "base") baseBox = o;
    }
    scene.add(g);
    return g;
  });
  const scale = D.scale;
  const flangeAxes = new THREE.AxesHelper(0.25 * scale);
  flangeAxes.matrixAutoUpdate = false;
  scene.add(flangeAxes);
  const world = new THREE.AxesHelper(0.4 * scale);
  world.material.transparent = true;
  world.material.opacity = 0.45;
  scene.add(world);

  // flange trail: the page's own forward kinematics of every sample
  const flangeTrail = new Float32Array(3 * N);
  let bbox = new THREE.Box3();
  for (let k = 0; k < N; k++) {
    const poses = fk(k);
    const f = poses[robot.flange].p;
    flangeTrail.set(f, 3 * k);
    bbox.expandByPoint(new THREE.Vector3(...f));
    bbox.expandByPoint(new THREE.Vector3(...row("base_p", k)));
  }
  const trailGeo = new THREE.BufferGeometry();
  trailGeo.setAttribute("position", new THREE.BufferAttribute(flangeTrail, 3));
  const trail = new THREE.Line(trailGeo, new THREE.LineBasicMaterial({ color: 0x5fe0c0 }));
  trail.frustumCulled = false;
  scene.add(trail);

  // the target: the equivalent box of its inertia at its centre of mass, and its grasp frame
  let target = null;
  if (D.target) {
    const t = D.target;
    const group = new THREE.Group();
    group.matrixAutoUpdate = false;
    const box = placed(new THREE.Mesh(new THREE.BoxGeometry(...t.size),
      new THREE.MeshLambertMaterial({ color: palette.target, transparent: true, opacity: 0.55, depthWrite: false })), rpy(t.rpy), [0, 0, 0]);
    group.add(box);
    const grasp = new THREE.AxesHelper(0.2 * scale);
    grasp.matrixAutoUpdate = false;
    setPose(grasp, rpy([0, 0, 0]), t.com.map((c) => -c));
    group.add(grasp);
    scene.add(group);
    target = group;
    for (let k = 0; k < N; k++) bbox.expandByPoint(new THREE.Vector3(...row("target_p", k)));
  }
  // the system's centre of mass
  let com = null;
  if (has("com")) {
    // drawn over everything: it is inside the base most of the time
    com = new THREE.Mesh(new THREE.SphereGeometry(0.035 * scale, 16, 12), new THREE.MeshBasicMaterial({ color: 0xff4a4a, depthTest: false }));
    com.renderOrder = 10;
    scene.add(com);
  }
  // optional vectors: grasp force (at the flange), base actuation torque (at the base), momentum
  const vectors = [];
  function vector(name, color, label) {
    if (!has(name)) return;
    const a = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 1, color, 0.06 * scale, 0.035 * scale);
    a.userData = { name, label, gain: D.vectors[name] };
    a.traverse((o) => { if (o.material) o.material.depthTest = false; o.renderOrder = 11; });
    scene.add(a);
    vectors.push(a);
  }
  vector("grasp_force", 0xffb040, "grasp force");
  vector("actuation", 0xc070ff, "base actuation torque");
  vector("L", 0x40c0ff, "angular momentum");

  // ------------------------------------------------------------------ camera
  // the home view frames the flange's path, the base's and the target's, and the scene at the start
  update0();
  for (const o of target ? [...linkObjects, target] : linkObjects) bbox.union(new THREE.Box3().setFromObject(o));
  const home = (() => {
    const c = bbox.getCenter(new THREE.Vector3());
    const r = Math.max(bbox.getSize(new THREE.Vector3()).length() / 2 + 0.45 * scale, 0.9 * scale);
    return { center: c, distance: r / Math.sin((camera.fov * Math.PI) / 360) * 0.85, az: -0.95, el: 0.38 };
  })();
  const view = { az: home.az, el: home.el, distance: home.distance, pan: new THREE.Vector3(), follow: true };
  function followPoint(k) {
    if (has("com")) return new THREE.Vector3(...row("com", k));
    return new THREE.Vector3(...row("base_p", k));
  }
  const followHome = followPoint(0);
  function update0() {
    fk(0).forEach((P, i) => { setPose(linkObjects[i], P.R, P.p); });
    if (target) setPose(target, quat(row("target_q", 0)), row("target_p", 0));
    scene.updateMatrixWorld(true);
  }
  function placeCamera(k) {
    const centre = view.follow
      ? home.center.clone().add(followPoint(k).sub(followHome)).add(view.pan)
      : home.center.clone().add(view.pan);
    const ce = Math.cos(view.el);
    camera.position.set(
      centre.x + view.distance * ce * Math.cos(view.az),
      centre.y + view.distance * ce * Math.sin(view.az),
      centre.z + view.distance * Math.sin(view.el));
    camera.lookAt(centre);
    camera.updateMatrixWorld();
  }

  // ------------------------------------------------------------------ state and drawing
  const state = { t: T[0], k: 0, playing: false, speed: 1, dirty: true };
  const el = (id) => document.getElementById(id);
  const fmt = (x, d) => (Number.isFinite(x) ? x.toFixed(d) : "–");
  const norm = (v) => Math.hypot(v[0], v[1], v[2]);
  function update(k) {
    const poses = fk(k);
    poses.forEach((P, i) => setPose(linkObjects[i], P.R, P.p));
    const F = poses[robot.flange];
    setPose(flangeAxes, F.R, F.p);
    trailGeo.setDrawRange(0, k + 1);
    if (target) setPose(target, quat(row("target_q", k)), row("target_p", k));
    if (com) com.position.set(...row("com", k));
    const Rb = quat(row("base_q", k));
    for (const a of vectors) {
      let v = row(a.userData.name, k), at = F.p;
      if (a.userData.name === "grasp_force") v = apply(F.R, v); // flange frame -> inertial
      else if (a.userData.name === "actuation") { v = apply(Rb, v); at = row("base_p", k); }
      else at = has("com") ? row("com", k) : row("base_p", k);
      const n = norm(v);
      a.visible = el("vectors").checked && n * a.userData.gain > 1e-4;
      if (a.visible) {
        a.position.set(...at);
        a.setDirection(new THREE.Vector3(v[0] / n, v[1] / n, v[2] / n));
        a.setLength(n * a.userData.gain, 0.06 * scale, 0.035 * scale);
      }
    }
    trail.visible = el("trail").checked;
    placeCamera(k);
    // readout
    const parts = [`t = ${fmt(T[k], 3)} s of ${fmt(T[N - 1], 2)} s`];
    if (has("err")) parts.push(`|Δp| = ${fmt(norm(row("err", k)) * 1e3, 3)} mm`);
    if (has("L")) parts.push(`|L| = ${fmt(norm(row("L", k)), 4)} N·m·s`);
    if (has("P")) parts.push(`|P| = ${fmt(norm(row("P", k)), 4)} N·s`);
    if (has("grasped")) parts.push(`grasped: ${row("grasped", k)[0] > 0.5 ? "yes" : "no"}`);
    el("readout").textContent = parts.join("   ");
    el("slider").value = String(k);
  }
  function resize() {
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== w || canvas.height !== h) renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  function render() {
    resize();
    update(state.k);
    renderer.render(scene, camera);
    state.dirty = false;
  }
  function setTime(t) {
    state.t = Math.min(Math.max(t, T[0]), T[N - 1]);
    state.k = sampleAt(state.t);
    render();
    return state.k;
  }
  function setPlaying(p) {
    state.playing = p && state.k < N - 1;
    el("play").textContent = state.playing ? "❚❚ pause" : "▶ play";
  }

  // ------------------------------------------------------------------ controls
  el("slider").max = String(N - 1);
  el("slider").addEventListener("input", () => { setPlaying(false); setTime(T[Number(el("slider").value)]); });
  el("play").addEventListener("click", () => {
    if (state.k >= N - 1) setTime(T[0]);
    setPlaying(!state.playing);
  });
  el("speed").addEventListener("change", () => { state.speed = Number(el("speed").value); });
  el("follow").addEventListener("change", () => { view.follow = el("follow").checked; view.pan.set(0, 0, 0); state.dirty = true; });
  for (const id of ["trail", "vectors"]) el(id).addEventListener("change", () => { state.dirty = true; });
  el("reset").addEventListener("click", () => {
    Object.assign(view, { az: home.az, el: home.el, distance: home.distance, follow: true });
    view.pan.set(0, 0, 0);
    el("follow").checked = true;
    state.dirty = true;
  });
  window.addEventListener("keydown", (e) => { if (e.code === "Space") { e.preventDefault(); el("play").click(); } });
  let drag = null;
  canvas.addEventListener("pointerdown", (e) => { drag = { x: e.clientX, y: e.clientY, pan: e.button !== 0 || e.shiftKey }; canvas.setPointerCapture(e.pointerId); });
  canvas.addEventListener("pointerup", () => { drag = null; });
  canvas.addEventListener("contextmenu", (e) => e.preventDefault());
  canvas.addEventListener("pointermove", (e) => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    drag.x = e.clientX; drag.y = e.clientY;
    if (drag.pan) {
      const s = view.distance / canvas.clientHeight;
      const right = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 0);
      const up = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 1);
      view.pan.addScaledVector(right, -dx * s).addScaledVector(up, dy * s);
    } else {
      view.az -= dx * 0.006;
      view.el = Math.min(Math.max(view.el + dy * 0.006, -1.5), 1.5);
    }
    state.dirty = true;
  });
  canvas.addEventListener("wheel", (e) => { e.preventDefault(); view.distance *= Math.exp(e.deltaY * 0.001); state.dirty = true; }, { passive: false });
  window.addEventListener("resize", () => { state.dirty = true; });

  // #t=SECONDS: paused at that time; no fragment: from the start, playing
  function fromHash() {
    const m = /(?:^#|&)t=([-+0-9.eE]+)/.exec(location.hash);
    if (m) { setPlaying(false); setTime(Number(m[1])); return true; }
    return false;
  }
  window.addEventListener("hashchange", fromHash);
  let last = null;
  function frame(now) {
    if (state.playing && last !== null) {
      state.t = Math.min(state.t + ((now - last) / 1000) * state.speed, T[N - 1]);
      const k = sampleAt(state.t);
      if (k !== state.k) { state.k = k; state.dirty = true; }
      if (state.t >= T[N - 1]) setPlaying(false);
    }
    last = now;
    if (state.dirty) render();
    requestAnimationFrame(frame);
  }

  /** n frames across the run (one of them at the grasp), w × h each, side by side, labelled. */
  function filmStrip(n = 6, w = 400, h = 300) {
    const times = [];
    for (let i = 0; i < n; i++) times.push(T[0] + ((T[N - 1] - T[0]) * i) / (n - 1));
    if (D.grasp_index !== null) {
      const tg = T[D.grasp_index + 1 < N ? D.grasp_index + 1 : D.grasp_index];
      let best = 1;
      for (let i = 1; i < n - 1; i++) if (Math.abs(times[i] - tg) < Math.abs(times[best] - tg)) best = i;
      times[best] = tg;
    }
    const out = document.createElement("canvas");
    out.width = n * w;
    out.height = h;
    const ctx = out.getContext("2d");
    const saved = { k: state.k, w: canvas.style.width, h: canvas.style.height };
    canvas.style.width = w + "px";
    canvas.style.height = h + "px";
    times.forEach((t, i) => {
      setTime(t);
      ctx.drawImage(canvas, i * w, 0, w, h);
      ctx.fillStyle = "rgba(255,255,255,0.92)";
      ctx.font = "bold 16px sans-serif";
      const grasped = has("grasped") && row("grasped", state.k)[0] > 0.5;
      ctx.fillText(`t = ${fmt(T[state.k], 2)} s${grasped ? " · grasped" : ""}`, i * w + 10, 24);
      if (i > 0) { ctx.fillStyle = "#000"; ctx.fillRect(i * w, 0, 2, h); }
    });
    canvas.style.width = saved.w;
    canvas.style.height = saved.h;
    setTime(T[saved.k]);
    return out.toDataURL("image/png");
  }

  window.replay = {
    meta: D.meta, times: T, samples: N, errors, drawn,
    setTime, sampleAt, filmStrip,
    /** the flange's pose at sample k from the page's kinematics: p (m) and R (row-major) */
    fk: (k) => { const F = fk(k)[robot.flange]; return { p: F.p, R: F.R }; },
    /** where the base box is drawn: its centre in the world (from the scene's own matrices) */
    baseBoxCenter: () => { if (!baseBox) return null; baseBox.updateWorldMatrix(true, false); return baseBox.getWorldPosition(new THREE.Vector3()).toArray(); },
    /** the camera's projection × view matrix (column-major) and the canvas size in CSS pixels */
    camera: () => ({ matrix: camera.projectionMatrix.clone().multiply(camera.matrixWorldInverse).toArray(), width: canvas.clientWidth, height: canvas.clientHeight }),
    /** a world point in CSS pixels of the canvas, with the page's camera */
    project: (x) => { const v = new THREE.Vector3(...x).project(camera); return [(v.x + 1) / 2 * canvas.clientWidth, (1 - v.y) / 2 * canvas.clientHeight]; },
  };
  if (!fromHash()) { setTime(T[0]); setPlaying(true); }
  window.replay.ready = true;
  requestAnimationFrame(frame);
})();
