// puma-blocks viewer: draws the arm from its URDF link tree, the table, the obstacles and the blocks, and
// plays the solution's trajectory. The C++ side inlines this file as the one module script of a
// self-contained page; it imports nothing by name: three.js comes as text in #puma-three and is imported
// through blob URLs (a page opened from disk can fetch nothing, and inline modules cannot import each
// other). The world frame is the planner's: metres, z up, z = 0 the table top.
//
// For tests: window.viewer = {ready, seek(t), state(), play(), pause(), start, end}; the URL hash
// "#t=12.5", "#t=start" or "#t=end" seeks on load.

const messageBox = document.getElementById('message');

async function importThree() {
  const sources = JSON.parse(document.getElementById('puma-three').textContent);
  const blobUrl = (text) => URL.createObjectURL(new Blob([text], { type: 'text/javascript' }));
  // Points a module's bare or relative import at the blob URL of the module it names.
  const relink = (name, specifier, url) => {
    const text = sources[name];
    const needle = `from '${specifier}'`;
    if (!text.includes(needle)) throw new Error(`${name} (three ${sources.version}) has no import from '${specifier}'`);
    return text.split(needle).join(`from ${JSON.stringify(url)}`);
  };
  const coreUrl = blobUrl(sources['three.core.js']);
  const threeUrl = blobUrl(relink('three.module.js', './three.core.js', coreUrl));
  const controlsUrl = blobUrl(relink('OrbitControls.js', 'three', threeUrl));
  const THREE = await import(threeUrl);
  const { OrbitControls } = await import(controlsUrl);
  return { THREE, OrbitControls };
}

// ---- Pure helpers (no three.js) -------------------------------------------------------------------

// The trajectory as a function of time: linear in joint space between consecutive points, held at the
// first and last point outside their times. Points are in non-decreasing time order (checked by C++).
function makeTrajectory(points) {
  const times = points.map((p) => p.t);
  const n = points.length;
  return {
    start: times[0],
    end: times[n - 1],
    at(t) {
      if (t <= times[0]) return points[0].q.slice();
      if (t >= times[n - 1]) return points[n - 1].q.slice();
      let lo = 0;
      let hi = n - 1;  // invariant: times[lo] <= t < times[hi]
      while (hi - lo > 1) {
        const mid = (lo + hi) >> 1;
        if (times[mid] <= t) lo = mid; else hi = mid;
      }
      const a = points[lo].q;
      const b = points[hi].q;
      const s = (t - times[lo]) / (times[hi] - times[lo]);
      return a.map((v, j) => v + s * (b[j] - v));
    },
  };
}

// Index (in the moves array) of the move under way at t: the last one that has started and not ended.
function currentMoveAt(moves, t) {
  let current = null;
  moves.forEach((m, i) => { if (m.t_start <= t && t <= m.t_end) current = i; });
  return current;
}

const fmt = (x, digits = 2) => Number(x).toFixed(digits);

// ---- The 3D scene ---------------------------------------------------------------------------------

function makeViewer(THREE, OrbitControls, data) {
  const { robot, scene: world, solution } = data;
  const matrixOf = (rowMajor) => new THREE.Matrix4().set(...rowMajor);
  const rowMajorOf = (m) => { const e = m.elements; const out = []; for (let r = 0; r < 4; ++r) for (let c = 0; c < 4; ++c) out.push(e[c * 4 + r]); return out; };
  const srgb = (rgb) => new THREE.Color().setRGB(rgb[0], rgb[1], rgb[2], THREE.SRGBColorSpace);
  const fixed = (object, matrix) => { object.matrixAutoUpdate = false; object.matrix.copy(matrix); return object; };

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xdde4ec);

  function material(rgb, opacity = 1) {
    return new THREE.MeshStandardMaterial({ color: srgb(rgb), roughness: 0.65, metalness: 0.05,
                                            transparent: opacity < 1, opacity, depthWrite: opacity >= 1 });
  }
  // URDF and scenario cylinders run along their local z; three's along y.
  function geometryOf(type, size) {
    if (type === 'box') return new THREE.BoxGeometry(size[0], size[1], size[2]);
    if (type === 'cylinder') return new THREE.CylinderGeometry(size[0], size[0], size[1], 40).rotateX(Math.PI / 2);
    if (type === 'sphere') return new THREE.SphereGeometry(size[0], 32, 16);
    throw new Error(`unknown geometry type '${type}'`);
  }
  function mesh(geometry, mat, outline) {
    const m = new THREE.Mesh(geometry, mat);
    m.castShadow = true;
    m.receiveShadow = true;
    if (outline) m.add(new THREE.LineSegments(new THREE.EdgesGeometry(geometry, 30),
                                              new THREE.LineBasicMaterial({ color: outline })));
    return m;
  }

  // The arm: per link a fixed joint-origin frame, then the link frame turned about its axis by q.
  const robotRoot = fixed(new THREE.Group(), matrixOf(robot.base_pose));
  scene.add(robotRoot);
  const linkFrames = [];
  const joints = [];
  for (const link of robot.links) {
    const parent = link.parent < 0 ? robotRoot : linkFrames[link.parent];
    const jointFrame = fixed(new THREE.Group(), matrixOf(link.origin));
    const frame = new THREE.Group();
    frame.name = link.name;
    jointFrame.add(frame);
    parent.add(jointFrame);
    if (link.joint >= 0) joints.push({ frame, joint: link.joint, axis: new THREE.Vector3(...link.axis).normalize() });
    for (const v of link.visuals) {
      const m = mesh(geometryOf(v.type, v.size), material(v.rgba, v.rgba[3]));
      frame.add(fixed(m, matrixOf(v.origin)));
    }
    linkFrames.push(frame);
  }
  const toolFrame = linkFrames[robot.tool_link];
  function setJoints(q) {
    for (const j of joints) j.frame.quaternion.setFromAxisAngle(j.axis, q[j.joint]);
    robotRoot.updateMatrixWorld(true);
  }
  const toolWorld = () => toolFrame.matrixWorld.clone();

  // Table, obstacles, goal marker.
  const tableTop = world.table.center[2] + world.table.size[2] / 2;
  scene.add(fixed(mesh(geometryOf('box', world.table.size), material([0.78, 0.64, 0.47])),
                  new THREE.Matrix4().makeTranslation(...world.table.center)));
  for (const o of world.obstacles) {
    const geometry = o.shape === 'box' ? geometryOf('box', o.size) : geometryOf('cylinder', [o.radius, o.height]);
    const m = mesh(geometry, material([0.5, 0.58, 0.68], 0.45), 0x51606f);
    m.castShadow = false;
    m.name = o.name;
    scene.add(fixed(m, new THREE.Matrix4().makeTranslation(...o.center)));
  }
  if (world.goal) {
    const r = world.block_radius;
    const ring = new THREE.Mesh(new THREE.RingGeometry(r * 1.15, r * 1.45, 48),
                                new THREE.MeshBasicMaterial({ color: 0x2f6fdf, transparent: true, opacity: 0.6 }));
    scene.add(fixed(ring, new THREE.Matrix4().makeTranslation(world.goal.at[0], world.goal.at[1], tableTop + 0.0005)));
  }

  // Blocks.
  const blockGeometry = geometryOf('cylinder', [world.block_radius, world.block_height]);
  const blocks = world.blocks.map((b) => {
    const m = mesh(blockGeometry, material(b.colour), 0x30343a);
    m.matrixAutoUpdate = false;
    m.name = b.name;
    scene.add(m);
    return { name: b.name, colour: b.colour, start: b.position, mesh: m };
  });

  const trajectory = makeTrajectory(solution.trajectory.points);
  const moves = solution.moves;
  const events = solution.events || [];
  const start = trajectory.start;
  const end = Math.max(trajectory.end, ...events.map((e) => e.t), ...moves.map((m) => m.t_end));

  // Per block, the spans in which it rests at a position or is held at a fixed pose relative to the tool
  // (taken at attach time from the block's resting position and the tool pose then).
  const spans = new Map(blocks.map((b) => [b.name, [{ t: -Infinity, position: b.start }]]));
  for (const e of events) {
    const list = spans.get(e.block);
    const last = list[list.length - 1];
    setJoints(trajectory.at(e.t));
    if (e.kind === 'attach') {
      const offset = toolWorld().invert().multiply(new THREE.Matrix4().makeTranslation(...last.position));
      list.push({ t: e.t, offset });
    } else {
      const held = new THREE.Vector3().setFromMatrixPosition(toolWorld().multiply(last.offset));
      list.push({ t: e.t, position: e.position || held.toArray() });
    }
  }
  const spanAt = (list, t) => { let s = list[0]; for (const x of list) if (x.t <= t) s = x; return s; };

  // The tool's path over the whole trajectory, as a faint line.
  const trail = solution.trajectory.points.map((p) => { setJoints(p.q); return new THREE.Vector3().setFromMatrixPosition(toolFrame.matrixWorld); });
  if (trail.length > 1) {
    scene.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(trail),
                             new THREE.LineBasicMaterial({ color: 0x2f6fdf, transparent: true, opacity: 0.45 })));
  }

  // Floor grid under everything (the pedestal's foot), lights, camera.
  const bounds = new THREE.Box3().setFromObject(scene);
  const grid = new THREE.GridHelper(4, 40, 0x9aa6b4, 0xbfc8d2);
  grid.rotation.x = Math.PI / 2;
  grid.position.set(0, 0.4, bounds.min.z);
  scene.add(grid);
  const hemisphere = new THREE.HemisphereLight(0xffffff, 0x7d8796, 1.6);
  hemisphere.position.set(0, 0, 1);
  scene.add(hemisphere);
  const sun = new THREE.DirectionalLight(0xffffff, 2.2);
  sun.position.set(1.2, -0.6, 2.6);
  sun.target.position.set(0, 0.5, 0);
  sun.castShadow = true;
  sun.shadow.mapSize.set(1024, 1024);
  Object.assign(sun.shadow.camera, { left: -1.6, right: 1.6, top: 1.6, bottom: -1.6, near: 0.5, far: 6 });
  sun.shadow.bias = -0.0005;
  scene.add(sun, sun.target);

  const container = document.getElementById('view');
  const renderer = new THREE.WebGLRenderer({ antialias: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = THREE.PCFShadowMap;
  container.appendChild(renderer.domElement);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.02, 30);
  camera.up.set(0, 0, 1);
  // From beyond the table's far edge, looking back at the arm: both sides of a wall across the table show.
  const target = new THREE.Vector3(world.table.center[0], world.table.center[1] - 0.3, tableTop + 0.45);
  camera.position.copy(target).add(new THREE.Vector3(0.95, 2.6, 1.35));
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(target);
  controls.update();

  let dirty = true;
  controls.addEventListener('change', () => { dirty = true; });
  function resize() {
    const w = Math.max(1, container.clientWidth);
    const h = Math.max(1, container.clientHeight);
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    dirty = true;
  }
  new ResizeObserver(resize).observe(container);
  resize();

  // ---- State at a time ----
  let time = start;
  let q = trajectory.at(time);
  let currentMove = null;
  function setTime(t) {
    time = Math.min(end, Math.max(start, t));
    q = trajectory.at(time);
    setJoints(q);
    const tool = toolWorld();
    for (const b of blocks) {
      const s = spanAt(spans.get(b.name), time);
      if (s.offset) b.mesh.matrix.multiplyMatrices(tool, s.offset);
      else b.mesh.matrix.makeTranslation(...s.position);
      b.mesh.matrixWorldNeedsUpdate = true;
      b.held = Boolean(s.offset);
    }
    scene.updateMatrixWorld(true);
    currentMove = currentMoveAt(moves, time);
    dirty = true;
    ui.show(time, currentMove);
  }
  function state() {
    const move = currentMove === null ? null : moves[currentMove];
    return {
      t: time,
      q: q.slice(),
      tool: rowMajorOf(toolWorld()),
      blocks: blocks.map((b) => ({ name: b.name, position: new THREE.Vector3().setFromMatrixPosition(b.mesh.matrix).toArray(), held: b.held })),
      currentMove: move === null ? null : (Number.isInteger(move.index) ? move.index : currentMove),
    };
  }
  function render() { renderer.render(scene, camera); dirty = false; }

  // ---- Panel and controls ----
  const ui = makeUi(data, moves, blocks, start, end);
  let playing = false;
  let speed = 1;
  let lastFrame = null;
  function play() { if (time >= end) setTime(start); playing = true; ui.setPlaying(true); }
  function pause() { playing = false; ui.setPlaying(false); }
  ui.onPlay(() => (playing ? pause() : play()));
  ui.onSpeed((s) => { speed = s; });
  ui.onSeek((t) => setTime(t));
  function frame(now) {
    if (playing && lastFrame !== null) {
      setTime(time + ((now - lastFrame) / 1000) * speed);
      if (time >= end) pause();
    }
    lastFrame = now;
    if (dirty) render();
    requestAnimationFrame(frame);
  }

  setTime(start);
  render();
  requestAnimationFrame(frame);
  return {
    start, end,
    seek(t) { setTime(t); render(); return state(); },
    state, play, pause,
    playing: () => playing,
  };
}

// ---- The side panel and the controls bar ----------------------------------------------------------

// The tooltip of the ratios the panel shows.
const zonedBoundNote = 'The zoned lower bound: no trajectory through the same rests that keeps the straight tool lines at the '
  + 'grasps and releases is faster (docs/output-formats.md).';

// What a move's line under its title says: how long it took against its lower bound (the zoned one, which also
// counts the straight tool lines), the clearance its transfers kept, the arms, and how each transfer's path was
// made. A motion that did not succeed is named with its status, so a failed move shows where it stopped.
function moveSummary(m) {
  const motions = m.motions || [];
  const parts = [];
  if (Number.isFinite(m.duration_s) && m.duration_s > 0) {
    parts.push(`${fmt(m.duration_s, 1)} s` + (Number.isFinite(m.zone_ratio) && m.zone_ratio > 0 ? ` (${fmt(m.zone_ratio)}× bound)` : ''));
  }
  const transfers = motions.filter((x) => String(x.kind).startsWith('transfer'));
  const clearances = transfers.map((x) => x.min_clearance_m).filter(Number.isFinite);
  if (clearances.length) parts.push(`clearance ${fmt(Math.min(...clearances) * 1000, 1)} mm`);
  if (m.arms) parts.push(`arms ${m.arms.pick}/${m.arms.place}`);
  const methods = transfers.map((x) => x.method).filter(Boolean);
  if (methods.length) parts.push(`paths ${methods.join('/')}`);
  const unfinished = motions.filter((x) => x.status && x.status !== 'exact' && x.status !== 'valid');
  for (const x of unfinished) parts.push(`${x.kind} ${x.status}`);
  return parts.join(' · ');
}

function makeUi(data, moves, blocks, start, end) {
  const { solution, scene } = data;
  const el = (tag, props = {}, ...children) => { const e = Object.assign(document.createElement(tag), props); e.append(...children); return e; };
  const colourOf = new Map(blocks.map((b) => [b.name, b.colour]));
  const css = (rgb) => `rgb(${rgb.map((c) => Math.round(c * 255)).join(',')})`;

  document.getElementById('title').textContent = solution.scenario || scene.name || 'puma-blocks';
  const meta = document.getElementById('meta');
  meta.append(el('span', { className: `badge ${solution.status === 'solved' ? 'solved' : 'failed'}`, textContent: solution.status }));
  const facts = [];
  if (solution.strategy) facts.push(`strategy ${solution.strategy}`);
  if (solution.planner) facts.push(`planner ${solution.planner}`);
  if (solution.seed !== undefined) facts.push(`seed ${solution.seed}`);
  facts.push(`${moves.length} move${moves.length === 1 ? '' : 's'}`, `${fmt(end - start, 1)} s of motion`);
  const zoneRatio = solution.trajectory && solution.trajectory.zone_ratio;
  if (Number.isFinite(zoneRatio) && zoneRatio > 0) facts.push(`${fmt(zoneRatio)}× the zoned lower bound`);
  if (solution.timing && Number.isFinite(solution.timing.total_s)) facts.push(`solved in ${fmt(solution.timing.total_s, 3)} s`);
  meta.append(` ${facts.join(' · ')}`);
  meta.title = zonedBoundNote;

  const failure = solution.failure;
  if (failure) {
    const box = document.getElementById('failure');
    const where = Number.isInteger(failure.move) ? `Move ${failure.move + 1} failed: ` : 'Failed: ';
    box.textContent = where + failure.reason;
    box.hidden = false;
  }

  const list = document.getElementById('moves');
  const items = moves.map((m, i) => {
    const onto = m.onto !== undefined ? m.onto : (m.to ? `(${m.to.map((x) => fmt(x)).join(', ')})` : '?');
    const motions = moveSummary(m);
    const li = el('li', {},
      el('span', { className: 'times', textContent: `${fmt(m.t_start, 1)}–${fmt(m.t_end, 1)} s` }),
      el('span', { className: 'swatch', style: `background:${css(colourOf.get(m.block) || [0.5, 0.5, 0.5])}` }),
      `${(Number.isInteger(m.index) ? m.index : i) + 1}. ${m.block} → ${onto}`);
    if (motions) li.append(el('div', { className: 'motions', textContent: motions, title: zonedBoundNote }));
    if (failure && failure.move === (Number.isInteger(m.index) ? m.index : i)) li.classList.add('failed');
    li.addEventListener('click', () => handlers.seek(m.t_start));
    list.append(li);
    return li;
  });

  const playButton = document.getElementById('play');
  const speedSelect = document.getElementById('speed');
  const slider = document.getElementById('slider');
  const timeLabel = document.getElementById('time');
  slider.min = String(start);
  slider.max = String(end);
  slider.step = String(Math.max((end - start) / 2000, 0.001));
  const handlers = { play: () => {}, speed: () => {}, seek: () => {} };
  playButton.addEventListener('click', () => handlers.play());
  speedSelect.addEventListener('change', () => handlers.speed(Number(speedSelect.value)));
  slider.addEventListener('input', () => handlers.seek(Number(slider.value)));

  let shown = null;
  return {
    onPlay(f) { handlers.play = f; },
    onSpeed(f) { handlers.speed = f; },
    onSeek(f) { handlers.seek = f; },
    setPlaying(on) { playButton.textContent = on ? 'Pause' : 'Play'; },
    show(t, current) {
      if (document.activeElement !== slider) slider.value = String(t);
      timeLabel.textContent = `t = ${fmt(t)} / ${fmt(end)} s`;
      if (current === shown) return;
      if (shown !== null) items[shown].classList.remove('current');
      if (current !== null) { items[current].classList.add('current'); items[current].scrollIntoView({ block: 'nearest' }); }
      shown = current;
    },
  };
}

// ---- Start-up -------------------------------------------------------------------------------------

function seekFromHash(viewer) {
  const match = /(?:^#|&)t=([^&]+)/.exec(window.location.hash);
  if (!match) return;
  const value = decodeURIComponent(match[1]);
  if (value === 'end') viewer.seek(viewer.end);
  else if (value === 'start') viewer.seek(viewer.start);
  else if (Number.isFinite(Number(value))) viewer.seek(Number(value));
  else console.warn(`ignoring the URL hash: '#t=${value}' is not a time, 'start' or 'end'`);
}

try {
  const data = JSON.parse(document.getElementById('puma-data').textContent);
  const { THREE, OrbitControls } = await importThree();
  const viewer = makeViewer(THREE, OrbitControls, data);
  seekFromHash(viewer);
  window.addEventListener('hashchange', () => seekFromHash(viewer));
  window.viewer = { ...viewer, ready: true, threeRevision: THREE.REVISION };
} catch (error) {
  messageBox.textContent = `The viewer could not start: ${error.message}`;
  window.viewer = { ready: false, error: String(error) };
  throw error;
}
