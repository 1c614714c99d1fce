// The rmpd viewer: one scene, its paths, the robot animated along the chosen one. Its data is the
// JSON in <script id="rmpd-data"> (written by `rmpd view`): meshes as base64 little-endian arrays.
// An arm (space "joints") comes as one mesh per link and, per path, every link's pose at states
// densified in joint space (client/view/ViewerPage.cpp): the page interpolates between those.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

// Errors the page met, for the probe (and still on the console).
const errors = [];
window.addEventListener('error', (event) => errors.push(String(event.message)));
const consoleError = console.error.bind(console);
console.error = (...args) => { errors.push(args.map(String).join(' ')); consoleError(...args); };

const COLORS = [0xe6194b, 0x3cb44b, 0x4363d8, 0xf58231, 0x911eb4, 0x42d4f4, 0xf032e6, 0x9a6324];

function decode(base64, Type) {
  const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
  return new Type(bytes.buffer);
}

function meshGeometry(mesh) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(decode(mesh.vertices, Float32Array), 3));
  geometry.setIndex(new THREE.BufferAttribute(decode(mesh.indices, Uint32Array), 1));
  geometry.computeVertexNormals();
  return geometry;
}

// A state as a pose: R2 "x y", SE2 "x y yaw", SE3 "x y z qx qy qz qw".
function pose(space, v) {
  const position = new THREE.Vector3(v[0], v[1], space === 'SE3' ? v[2] : 0);
  const rotation = new THREE.Quaternion();
  if (space === 'SE3') rotation.set(v[3], v[4], v[5], v[6]).normalize();
  else if (space === 'SE2') rotation.setFromAxisAngle(new THREE.Vector3(0, 0, 1), v[2]);
  return { position, rotation };
}

// An arm path's link poses: per drawn state, per link, x y z qx qy qz qw.
function armPoses(packed, links) {
  const values = decode(packed, Float32Array);
  const states = [];
  for (let k = 0; k + 7 * links <= values.length; k += 7 * links) {
    const state = [];
    for (let l = 0; l < links; ++l) {
      const v = values.subarray(k + 7 * l, k + 7 * l + 7);
      state.push({ position: new THREE.Vector3(v[0], v[1], v[2]), rotation: new THREE.Quaternion(v[3], v[4], v[5], v[6]) });
    }
    states.push(state);
  }
  return states;
}

// Cumulative lengths of the path's translation, so that the scrubber moves at a constant speed.
function arcLengths(points) {
  const lengths = [0];
  for (let i = 1; i < points.length; ++i) lengths.push(lengths[i - 1] + points[i].distanceTo(points[i - 1]));
  return lengths;
}

function bitmapPlane(bitmap) {
  const cells = decode(bitmap.occupied, Uint8Array);
  const rgba = new Uint8Array(bitmap.width * bitmap.height * 4);
  for (let i = 0; i < cells.length; ++i) {
    const shade = cells[i] ? 60 : 235;
    rgba.set([shade, shade, shade, 255], 4 * i);
  }
  const texture = new THREE.DataTexture(rgba, bitmap.width, bitmap.height);
  texture.magFilter = THREE.NearestFilter;
  texture.needsUpdate = true;
  const w = bitmap.width * bitmap.cellSize;
  const h = bitmap.height * bitmap.cellSize;
  const plane = new THREE.Mesh(new THREE.PlaneGeometry(w, h), new THREE.MeshBasicMaterial({ map: texture }));
  plane.position.set(bitmap.originX + w / 2, bitmap.originY + h / 2, -0.01);
  return plane;
}

function main() {
  const data = JSON.parse(document.getElementById('rmpd-data').textContent);
  const canvas = document.getElementById('rmpd-canvas');
  // No antialiasing and Lambert shading: where WebGL runs in software (SwiftShader, a headless browser,
  // a machine without a GPU) they make a large scene's frame several times cheaper (README, Viewer).
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: false });
  renderer.setPixelRatio(window.devicePixelRatio);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x666677, 2.0));
  const sun = new THREE.DirectionalLight(0xffffff, 1.5);
  sun.position.set(1, 2, 3);
  scene.add(sun);

  const arm = data.space === 'joints';
  const threeD = arm || data.space === 'SE3';
  const box = new THREE.Box3();
  if (data.space === 'R2') {
    const plane = bitmapPlane(data.bitmap);
    scene.add(plane);
    box.expandByObject(plane);
  } else {
    const environment = new THREE.Mesh(meshGeometry(data.environment),
      new THREE.MeshLambertMaterial({ color: 0xb8bcc4, side: THREE.DoubleSide }));
    scene.add(environment);
    // An arm's cell can be far larger than its reach (a ground plane, a whole orchard row): the
    // view is framed on the arm along its paths instead.
    if (!arm) box.expandByObject(environment);
  }
  const robot = new THREE.Group();
  if (data.space === 'R2') {
    const size = Math.max(box.max.x - box.min.x, box.max.y - box.min.y) / 80;
    robot.add(new THREE.Mesh(new THREE.CircleGeometry(size, 24), new THREE.MeshBasicMaterial({ color: 0xff6600 })));
  } else {
    // A rigid robot's parts move together; an arm's links each by its own pose.
    for (const part of data.robot)
      robot.add(new THREE.Mesh(meshGeometry(part), new THREE.MeshLambertMaterial({ color: 0xff6600 })));
  }
  scene.add(robot);

  const paths = data.paths.map((path, i) => {
    const poses = arm ? armPoses(path.arm.linkPoses, data.robot.length) : path.states.map((s) => pose(data.space, s));
    const points = arm ? poses.map((p) => p[data.toolLink].position) : poses.map((p) => p.position);
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(points),
      new THREE.LineBasicMaterial({ color: COLORS[i % COLORS.length] }));
    scene.add(line);
    for (const p of points) box.expandByPoint(p);
    if (arm) for (const state of poses) for (const link of state) box.expandByPoint(link.position);
    return { ...path, poses, lengths: arm ? Array.from(decode(path.arm.progress, Float32Array)) : arcLengths(points) };
  });

  const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 1e6);
  if (box.isEmpty()) box.expandByObject(scene);  // an arm without a path: the whole cell
  const center = box.getCenter(new THREE.Vector3());
  const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 1e-3);
  camera.near = radius / 1000;
  camera.far = radius * 100;
  if (threeD) camera.position.copy(center).add(new THREE.Vector3(0.9, -1.6, 1.3).multiplyScalar(radius));
  else camera.position.copy(center).add(new THREE.Vector3(0, 0, 2.6 * radius));
  camera.up.set(0, threeD ? 0 : 1, threeD ? 1 : 0);
  camera.lookAt(center);
  const controls = new OrbitControls(camera, canvas);
  controls.target.copy(center);
  controls.update();

  const picker = document.getElementById('rmpd-path');
  const scrubber = document.getElementById('rmpd-scrubber');
  const play = document.getElementById('rmpd-play');
  const info = document.getElementById('rmpd-info');
  paths.forEach((p, i) => picker.add(new Option(p.name, String(i))));

  let chosen = 0;
  let fraction = 0;
  let playing = paths.length > 0;
  const q = new THREE.Quaternion();

  function placeRobot() {
    const path = paths[chosen];
    if (!path || path.poses.length === 0) { robot.visible = false; return; }
    robot.visible = true;
    const total = path.lengths[path.lengths.length - 1];
    const target = fraction * total;
    let i = 0;
    while (i + 2 < path.lengths.length && path.lengths[i + 1] < target) ++i;
    const span = path.lengths[i + 1] - path.lengths[i];
    const t = path.poses.length < 2 || span <= 0 ? 0 : Math.min(1, Math.max(0, (target - path.lengths[i]) / span));
    const a = path.poses[i];
    const b = path.poses[Math.min(i + 1, path.poses.length - 1)];
    const place = (object, from, to) => {
      object.position.lerpVectors(from.position, to.position, t);
      q.copy(from.rotation).slerp(to.rotation, t);
      object.quaternion.copy(q);
    };
    if (arm) robot.children.forEach((link, l) => place(link, a[l], b[l]));
    else place(robot, a, b);
  }

  function showInfo() {
    const path = paths[chosen];
    const lines = [`scene ${data.name} (${data.space})`];
    if (path) {
      lines.push(`path ${path.name}: ${path.states.length} states`);
      for (const [key, value] of Object.entries(path.numbers)) lines.push(`${key} ${value}`);
    }
    info.textContent = lines.join('\n');
  }

  function resize() {
    const w = canvas.clientWidth;
    const h = canvas.clientHeight;
    if (canvas.width !== w * window.devicePixelRatio || canvas.height !== h * window.devicePixelRatio) {
      renderer.setSize(w, h, false);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
    }
  }

  let last = performance.now();
  const frameTimes = [];
  function frame(now) {
    const dt = Math.min(0.1, (now - last) / 1000);
    last = now;
    if (playing && paths.length > 0) {
      fraction = (fraction + dt / 8) % 1;  // one pass in 8 s
      scrubber.value = String(Math.round(fraction * 1000));
    }
    resize();
    placeRobot();
    const begin = performance.now();
    renderer.render(scene, camera);
    frameTimes.push(performance.now() - begin);
    if (frameTimes.length > 120) frameTimes.shift();
    requestAnimationFrame(frame);
  }

  picker.addEventListener('change', () => { chosen = Number(picker.value); showInfo(); });
  scrubber.addEventListener('input', () => { fraction = Number(scrubber.value) / 1000; playing = false; play.textContent = 'play'; });
  play.addEventListener('click', () => { playing = !playing; play.textContent = playing ? 'pause' : 'play'; });
  play.textContent = playing ? 'pause' : 'play';

  // For tests and scripts: #t=0.25 opens paused at a quarter of the path.
  const hash = /t=([0-9.]+)/.exec(window.location.hash);
  if (hash) { fraction = Math.min(1, Number(hash[1])); playing = false; play.textContent = 'play'; }
  scrubber.value = String(Math.round(fraction * 1000));

  // What a test asks of the page: render at two fractions and count the pixels that changed, how
  // many pixels are not background, and the time a frame takes.
  window.rmpdViewer = {
    probe(f1, f2) {
      resize();
      const gl = renderer.getContext();
      const w = gl.drawingBufferWidth;
      const h = gl.drawingBufferHeight;
      const read = (f) => {
        fraction = f;
        placeRobot();
        renderer.render(scene, camera);
        const pixels = new Uint8Array(w * h * 4);
        gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
        return pixels;
      };
      const a = read(f1);
      const b = read(f2);
      let changed = 0;
      let drawn = 0;
      for (let i = 0; i < a.length; i += 4) {
        if (a[i] !== b[i] || a[i + 1] !== b[i + 1] || a[i + 2] !== b[i + 2]) ++changed;
        if (a[i] < 250 || a[i + 1] < 250 || a[i + 2] < 250) ++drawn;
      }
      // A frame's time until its pixels can be read back: gl.finish() does not wait in Chromium,
      // a read of one pixel does.
      const pixel = new Uint8Array(4);
      const times = [];
      for (let k = 0; k < 20; ++k) {
        const begin = performance.now();
        renderer.render(scene, camera);
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
        times.push(performance.now() - begin);
      }
      times.sort((x, y) => x - y);
      const mode = arm ? 'arm' : data.space === 'R2' ? 'bitmap' : 'rigid';
      return { width: w, height: h, drawn, changed, frameMs: times[10], mode };
    },
  };

  showInfo();
  placeRobot();
  requestAnimationFrame(frame);

  // #probe: run the probe at once and put its result in the page, for a headless browser's
  // --dump-dom (the viewer test). At once, before the load event, so that it needs no virtual time
  // budget: its frame times are then on the real clock.
  if (/probe/.test(window.location.hash)) {
    const result = window.rmpdViewer.probe(0.1, 0.9);
    result.errors = errors;
    const out = document.createElement('pre');
    out.id = 'rmpd-probe';
    out.textContent = JSON.stringify(result);
    document.body.appendChild(out);
  }
}


main();
