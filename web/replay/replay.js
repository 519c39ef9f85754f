// The replay page (docs/replay.md): draws window.AEROWRENCH_REPLAY (data.js, written by
// `aerowrench replay`) with three.js r111. Every body is placed by its logged world pose; there
// is no kinematics here. World frame W: z up, metres.
//
// URL parameters: t=SECONDS starts at that time; paused=1 starts paused; collision=1 starts with
// the collision shapes instead of the visuals. When the first frame
// is drawn the page sets <body data-status="ready" data-t="..."> and the #status text; every
// error (window.onerror, console.error) is counted in data-errors and listed in #status.
'use strict';

(function () {
  const statusEl = document.getElementById('status');
  const errors = [];
  function recordError(message) {
    errors.push(String(message));
    document.body.setAttribute('data-errors', String(errors.length));
    statusEl.textContent = 'errors: ' + errors.join(' | ');
  }
  window.addEventListener('error', (e) => recordError(e.message || 'error'));
  const consoleError = console.error.bind(console);
  console.error = function (...args) {
    recordError(args.join(' '));
    consoleError(...args);
  };

  const data = window.AEROWRENCH_REPLAY;
  if (!data || !window.THREE) {
    recordError(!data ? 'data.js did not load' : 'three.min.js did not load');
    return;
  }
  const params = new URLSearchParams(window.location.search);

  // ---- Scene -----------------------------------------------------------------------------
  const view = document.getElementById('view');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(view.clientWidth, view.clientHeight);
  view.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xdfe6ec);
  const camera = new THREE.PerspectiveCamera(45, view.clientWidth / view.clientHeight, 0.02, 200);
  camera.up.set(0, 0, 1);
  camera.position.set(-1.3, -1.6, 1.6);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.target.set(0, 0, 1);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x777788, 0.8));
  const sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(3, -2, 6);
  scene.add(sun);
  const ground = new THREE.Mesh(new THREE.PlaneBufferGeometry(40, 40),
    new THREE.MeshLambertMaterial({ color: 0xc8cfc4 }));
  scene.add(ground);
  const grid = new THREE.GridHelper(40, 80, 0x888888, 0xaaaaaa);
  grid.rotation.x = Math.PI / 2;  // GridHelper lies in x-z; W's ground is x-y
  grid.position.z = 0.001;
  scene.add(grid);
  window.addEventListener('resize', () => {
    camera.aspect = view.clientWidth / view.clientHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(view.clientWidth, view.clientHeight);
  });

  // ---- Geometry: URDF conventions (box centred, cylinder along z, mesh in its own frame) ----
  const meshGeometry = {};
  function meshBuffer(id) {
    if (!meshGeometry[id]) {
      const m = data.meshes[id];
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute(m.vertices_m, 3));
      g.setIndex(m.indices);
      g.computeVertexNormals();
      meshGeometry[id] = g;
    }
    return meshGeometry[id];
  }
  function shape(g) {
    if (g.type === 'box') return new THREE.BoxBufferGeometry(g.size_m[0], g.size_m[1], g.size_m[2]);
    if (g.type === 'sphere') return new THREE.SphereBufferGeometry(g.radius_m, 20, 14);
    if (g.type === 'cylinder') {
      const c = new THREE.CylinderBufferGeometry(g.radius_m, g.radius_m, g.length_m, 24);
      c.rotateX(Math.PI / 2);  // three.js cylinders run along y, URDF's along z
      return c;
    }
    return meshBuffer(g.mesh);
  }
  const palette = { link: 0x5c6f82, object: 0xd9822b, fixture: 0x8d6e4f };
  const ghostMaterial = new THREE.MeshLambertMaterial({
    color: 0x8888ff, transparent: true, opacity: 0.35, depthWrite: false,
  });
  function material(rgba, fallback, ghost) {
    if (ghost) return ghostMaterial;
    if (!rgba) return new THREE.MeshLambertMaterial({ color: fallback });
    return new THREE.MeshLambertMaterial({
      color: new THREE.Color(rgba[0], rgba[1], rgba[2]), transparent: rgba[3] < 1,
      opacity: rgba[3],
    });
  }
  function shapes(geometries, fallback, ghost) {
    const group = new THREE.Group();
    for (const g of geometries) {
      const mesh = new THREE.Mesh(shape(g), material(g.rgba, fallback, ghost));
      mesh.position.fromArray(g.origin_xyz_m);
      mesh.quaternion.fromArray(g.origin_quat_xyzw);
      group.add(mesh);
    }
    return group;
  }
  // A body: its <visual> elements in their URDF colours and its collision geometry, one of the
  // two shown (the "collision shapes" box; a body without visuals always shows its collision
  // geometry).
  function bodyGroup(body, ghost) {
    const group = new THREE.Group();
    const color = body.kind === 'link' ? palette.link : body.moves ? palette.object : palette.fixture;
    group.userData.collision = shapes(body.geometry, color, ghost);
    group.add(group.userData.collision);
    if (body.visual && body.visual.length > 0) {
      group.userData.visual = shapes(body.visual, color, ghost);
      group.add(group.userData.visual);
    }
    scene.add(group);
    return group;
  }
  function showCollision(groups, collision) {
    for (const group of groups) {
      if (!group || !group.userData.visual) continue;
      group.userData.visual.visible = !collision;
      group.userData.collision.visible = collision;
    }
  }

  function decodeFrames(base64) {
    const bytes = atob(base64);
    const buffer = new ArrayBuffer(bytes.length);
    const view8 = new Uint8Array(buffer);
    for (let i = 0; i < bytes.length; ++i) view8[i] = bytes.charCodeAt(i);
    return new Float32Array(buffer);  // little-endian, as written
  }

  // A line through the points of a flat [x, y, z, ...] array; points with a null (NaN in the
  // log: a row without a tool point) are left out.
  function polyline(values, color) {
    const flat = [];
    for (let i = 0; i + 2 < values.length; i += 3) {
      const p = values.slice(i, i + 3);
      if (p.every((x) => typeof x === 'number' && Number.isFinite(x))) flat.push(...p);
    }
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(flat, 3));
    const line = new THREE.Line(g, new THREE.LineBasicMaterial({ color }));
    scene.add(line);
    return line;
  }

  // ---- Runs ------------------------------------------------------------------------------
  // layout "ghost": the second run translucent in the first one's scene; "beside": each run in
  // its own half of the window, opaque, with its own paths and arrows, one camera for both.
  const beside = data.layout === 'beside' && data.runs.length > 1;
  function arrow(color) {
    const a = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 0.1, color,
      0.05, 0.03);
    scene.add(a);
    return a;
  }
  const runs = data.runs.map((run, index) => {
    const ghost = index > 0 && !beside;
    const header = run.header;
    const r = {
      run, header, ghost,
      frames: decodeFrames(run.poses_base64),
      stride: header.floats_per_frame,
      // A second run leaves out what does not move (tables): the first run draws them.
      groups: header.bodies.map((b) => (index > 0 && !b.moves ? null : bodyGroup(b, ghost))),
      rate: header.pose_rate_hz,
      decorations: [],
    };
    r.duration = run.frame_count > 0 ? r.frames[(run.frame_count - 1) * r.stride] : 0;
    if (index === 0 || beside) {
      const log = run.log;
      if (log.p_d) r.decorations.push(polyline(log.p_d, 0x2f9e44));
      if (log.p_tool) r.decorations.push(polyline(log.p_tool, 0xae3ec9));
      if (log.p) r.decorations.push(polyline(log.p, 0x495057));
      r.arrowHat = arrow(0xe8590c);
      r.arrowTrue = arrow(0x1c7ed6);
      r.decorations.push(r.arrowHat, r.arrowTrue);
    }
    return r;
  });
  const main = runs[0];
  const collisionBox = document.getElementById('collision');
  collisionBox.disabled = !runs.some((r) => r.groups.some((g) => g && g.userData.visual));
  collisionBox.checked = params.get('collision') === '1';
  const applyCollision = () => runs.forEach((r) => showCollision(r.groups, collisionBox.checked));
  collisionBox.onchange = applyCollision;
  applyCollision();

  // Fan jets: a translucent cone of the jet's half-speed radius R + S·x over 3 m downstream.
  for (const fan of main.header.fans || []) {
    const length = 3.0;
    const cone = new THREE.CylinderBufferGeometry(fan.nozzle_radius_m,
      fan.nozzle_radius_m + fan.spreading_rate * length, length, 32, 1, true);
    cone.translate(0, length / 2, 0);  // from the exit plane along +y
    const jet = new THREE.Mesh(cone, new THREE.MeshLambertMaterial({
      color: 0x74c0fc, transparent: true, opacity: 0.25, side: THREE.DoubleSide, depthWrite: false,
    }));
    jet.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0),
      new THREE.Vector3().fromArray(fan.direction_W).normalize());
    jet.position.fromArray(fan.exit_centre_W_m);
    scene.add(jet);
  }

  // ---- Time ------------------------------------------------------------------------------
  const playButton = document.getElementById('play');
  const speed = document.getElementById('speed');
  const timeline = document.getElementById('timeline');
  const follow = document.getElementById('follow');
  const ghostBox = document.getElementById('ghost');
  const arrowScale = document.getElementById('arrow_scale');
  const timeEl = document.getElementById('time');
  const phaseEl = document.getElementById('phase');
  const compensation = (run) => run.compensation === true ? 'with compensation'
    : run.compensation === false ? 'without compensation' : '';
  const describe = (run) => [run.scenario || run.dir, compensation(run), run.status]
    .filter((s) => s).join(', ');
  document.getElementById('title').textContent = runs.length < 2 ? describe(main.run)
    : (beside ? 'left: ' : '') + describe(main.run) + (beside ? ' — right: ' : ' — ghost: ') +
      describe(runs[1].run);
  timeline.max = String(main.duration);
  let t = Math.min(Math.max(parseFloat(params.get('t') || '0') || 0, 0), main.duration);
  let playing = params.get('paused') !== '1';
  playButton.textContent = playing ? 'pause' : 'play';
  playButton.onclick = () => {
    playing = !playing;
    playButton.textContent = playing ? 'pause' : 'play';
  };
  timeline.oninput = () => { t = parseFloat(timeline.value); };
  ghostBox.disabled = runs.length < 2;

  function frameIndex(r, time) {
    const count = r.run.frame_count;
    return Math.max(0, Math.min(count - 1, Math.round(time * r.rate)));
  }
  const vec = (flat, i) => new THREE.Vector3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
  function setArrow(arrow, origin, force) {
    const length = force.length() * parseFloat(arrowScale.value);
    arrow.visible = length > 1e-4;
    if (!arrow.visible) return;
    arrow.position.copy(origin);
    arrow.setDirection(force.clone().normalize());
    arrow.setLength(length, Math.min(0.05, 0.4 * length), Math.min(0.03, 0.25 * length));
  }
  function phaseAt(time) {
    const parts = [];
    for (const s of main.header.segments || []) {
      if (time >= s.t_begin_s && time <= s.t_end_s) parts.push('segment ' + s.label + ' (' + s.kind + ')');
    }
    for (const task of main.run.tasks || []) {
      if (time >= task.start_s && time <= task.end_s) parts.push('task ' + task.name + ' (' + task.kind + ')');
    }
    return parts.join(', ');
  }

  // Places every run's bodies and arrows at `time`.
  function place(time) {
    for (const r of runs) {
      const base = frameIndex(r, time) * r.stride;
      r.groups.forEach((group, b) => {
        if (!group) return;
        const o = base + 1 + 7 * b;
        group.position.set(r.frames[o], r.frames[o + 1], r.frames[o + 2]);
        group.quaternion.set(r.frames[o + 3], r.frames[o + 4], r.frames[o + 5], r.frames[o + 6]);
        group.visible = !r.ghost || ghostBox.checked;
      });
      for (const d of r.decorations) d.visible = true;  // arrows: setArrow decides below
      const log = r.run.log;
      if (!r.arrowHat || !log.t || log.t.length === 0) continue;
      const rate = 1 / (log.t.length > 1 ? log.t[1] - log.t[0] : 1);
      const row = Math.max(0, Math.min(log.t.length - 1, Math.round(time * rate)));
      const root = r.groups[0].position;
      if (log.f_hat) setArrow(r.arrowHat, root, vec(log.f_hat, row));
      if (log.f_true) setArrow(r.arrowTrue, root, vec(log.f_true, row));
    }
    const root = main.groups[0].position;
    if (follow.checked) {
      const offset = camera.position.clone().sub(controls.target);
      controls.target.copy(root);
      camera.position.copy(root).add(offset);
    }
    timeline.value = String(time);
    timeEl.textContent = 't = ' + time.toFixed(2) + ' s of ' + main.duration.toFixed(2) + ' s';
    phaseEl.textContent = phaseAt(time);
  }

  // Hides the bodies and decorations of every run but run `shown` (beside).
  function showRun(shown) {
    runs.forEach((r, index) => {
      if (index === shown) return;
      for (const group of r.groups) if (group) group.visible = false;
      for (const d of r.decorations) d.visible = false;
    });
  }
  function render() {
    const width = view.clientWidth, height = view.clientHeight;
    if (!beside || !ghostBox.checked) {
      if (beside) showRun(0);  // the second run hidden: the first one over the whole window
      renderer.setScissorTest(false);
      renderer.setViewport(0, 0, width, height);
      camera.aspect = width / height;
      camera.updateProjectionMatrix();
      renderer.render(scene, camera);
      return;
    }
    // Beside: the left half shows the first run, the right half the second, through the same
    // camera; with "camera follows" the right half's camera is moved by the offset between the
    // two bases, so each half keeps its own base at the centre.
    const half = Math.floor(width / 2);
    camera.aspect = half / height;
    camera.updateProjectionMatrix();
    renderer.setScissorTest(true);
    const states = runs.map((r) => ({
      groups: r.groups.map((g) => g && g.visible),
      decorations: r.decorations.map((d) => d.visible),
    }));
    const restore = () => runs.forEach((r, i) => {
      r.groups.forEach((g, k) => { if (g) g.visible = states[i].groups[k]; });
      r.decorations.forEach((d, k) => { d.visible = states[i].decorations[k]; });
    });
    [0, 1].forEach((shown) => {
      restore();
      showRun(shown);
      const shift = follow.checked && shown === 1
        ? runs[1].groups[0].position.clone().sub(main.groups[0].position) : new THREE.Vector3();
      camera.position.add(shift);
      camera.updateMatrixWorld();
      renderer.setViewport(shown * half, 0, half, height);
      renderer.setScissor(shown * half, 0, half, height);
      renderer.render(scene, camera);
      camera.position.sub(shift);
      camera.updateMatrixWorld();
    });
    restore();
    renderer.setScissorTest(false);
  }

  let last = null;
  let drawn = false;
  function frame(now) {
    if (last !== null && playing) {
      t += (now - last) / 1000 * parseFloat(speed.value);
      if (t > main.duration) t = 0;
    }
    last = now;
    place(t);
    controls.update();
    render();
    if (!drawn) {
      drawn = true;
      document.body.setAttribute('data-t', t.toFixed(3));
      document.body.setAttribute('data-status', 'ready');
      if (errors.length === 0) {
        statusEl.textContent = 'ready: ' + main.run.frame_count + ' frames, ' +
          main.header.bodies.length + ' bodies';
      }
    }
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);
})();
