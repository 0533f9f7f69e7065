// The replay page: the episode of episode.js (window.ADAM_EPISODE) drawn with three.js,
// world z up as in the simulation. With the URL hash #selftest it renders two frames,
// reads their pixels back and writes what it saw into #selftest (for the browser tests);
// with #t=SECONDS it opens paused at that time.
(function () {
  'use strict';
  var errors = [];
  window.addEventListener('error', function (e) { errors.push(String(e.message || e)); });
  var consoleError = console.error;
  console.error = function () {
    errors.push(Array.prototype.join.call(arguments, ' '));
    return consoleError.apply(console, arguments);
  };

  var E = window.ADAM_EPISODE;
  var view = document.getElementById('view');
  var fail = window.adamFail, report = window.adamReport;  // replay.html's
  if (typeof THREE === 'undefined' || !THREE.OrbitControls) return fail('three.js did not load');
  if (!E || !E.times || E.times.length === 0) return fail('episode.js holds no frames');

  var hash = window.location.hash;
  var selftest = hash === '#selftest';
  var nframe = E.times.length;
  var ncube = E.modules.length * 2;
  var edge = E.edge;

  // --- scene ---------------------------------------------------------------------------
  var renderer;
  try {
    renderer = new THREE.WebGLRenderer({antialias: !selftest, preserveDrawingBuffer: selftest});
  } catch (err) {
    return fail('WebGL is not available: ' + err.message);
  }
  renderer.setPixelRatio(selftest ? 1 : (window.devicePixelRatio || 1));
  renderer.setClearColor(0xeef1f4);
  renderer.shadowMap.enabled = true;
  view.appendChild(renderer.domElement);

  var scene = new THREE.Scene();
  var camera = new THREE.PerspectiveCamera(40, 1, 0.01, 500);
  camera.up.set(0, 0, 1);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f96, 0.55));
  var sun = new THREE.DirectionalLight(0xffffff, 0.65);
  sun.castShadow = true;
  sun.shadow.mapSize.set(1024, 1024);
  scene.add(sun);
  scene.add(sun.target);

  // lines every 10 cm (darker every metre), cut into short pieces: SwiftShader drops a line
  // whose end lies behind the camera, and the grid runs under it
  function groundGrid(middle, size) {
    var cells = Math.min(200, Math.round(size / 0.1)), cell = size / cells, pieces = 100;
    var points = [], colours = [], major = new THREE.Color(0x8c96a2), minor = new THREE.Color(0xb4bbc4);
    for (var i = 0; i <= cells; ++i) {
      var u = -size / 2 + i * cell, c = Math.abs(Math.round(u / cell * 10) % 100) === 0 ? major : minor;
      for (var j = 0; j < pieces; ++j) {
        var v0 = -size / 2 + j * size / pieces, v1 = v0 + size / pieces;
        points.push(u, v0, 0, u, v1, 0, v0, u, 0, v1, u, 0);
        for (var n = 0; n < 4; ++n) colours.push(c.r, c.g, c.b);
      }
    }
    var geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
    geometry.setAttribute('color', new THREE.Float32BufferAttribute(colours, 3));
    var grid = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({vertexColors: THREE.VertexColors}));
    grid.position.set(Math.round(middle.x), Math.round(middle.y), 0.0005);  // major lines on whole metres
    return grid;
  }

  function pos(k, c) { var i = (k * ncube + c) * 7; return new THREE.Vector3(E.poses[i], E.poses[i + 1], E.poses[i + 2]); }
  function com(k) { return new THREE.Vector3(E.com[3 * k], E.com[3 * k + 1], E.com[3 * k + 2]); }

  // the ground: a plane for the shadows and a 10 cm grid around the whole COM path
  var lo = new THREE.Vector2(Infinity, Infinity), hi = new THREE.Vector2(-Infinity, -Infinity);
  for (var k = 0; k < nframe; ++k) {
    var c0 = com(k);
    lo.min(new THREE.Vector2(c0.x, c0.y));
    hi.max(new THREE.Vector2(c0.x, c0.y));
  }
  var middle = new THREE.Vector2().addVectors(lo, hi).multiplyScalar(0.5);
  var size = Math.min(40, 2 * Math.ceil(Math.max(hi.x - lo.x, hi.y - lo.y) / 2 + 1));
  var plane = new THREE.Mesh(new THREE.PlaneBufferGeometry(size, size),
                             new THREE.MeshLambertMaterial({color: 0xf3f5f7}));
  plane.position.set(middle.x, middle.y, 0);
  plane.receiveShadow = true;
  scene.add(plane);
  scene.add(groundGrid(middle, size));

  // the centre of mass path, drawn on the ground as the movies draw it
  var trail = [];
  for (k = 0; k < nframe; ++k) { var ck = com(k); trail.push(ck.x, ck.y, 0.001); }
  var trailGeometry = new THREE.BufferGeometry();
  trailGeometry.setAttribute('position', new THREE.Float32BufferAttribute(trail, 3));
  scene.add(new THREE.Line(trailGeometry, new THREE.LineBasicMaterial({color: E.path_colour})));

  // the cubes: slightly inset boxes with darker edges, so that the seams stay visible
  var robot = new THREE.Group();
  scene.add(robot);
  var boxGeometry = new THREE.BoxBufferGeometry(edge * 0.97, edge * 0.97, edge * 0.97);
  var edgeGeometry = new THREE.EdgesGeometry(boxGeometry);
  var hingeGeometry = new THREE.CylinderBufferGeometry(edge * 0.13, edge * 0.13, edge * 1.16, 16);
  var hingeMaterial = new THREE.MeshLambertMaterial({color: E.hinge_colour});
  var cubes = [], meshes = [], hinges = [];
  for (var c = 0; c < ncube; ++c) {
    var m = c >> 1;
    var colour = new THREE.Color(E.colours[E.kinds[m]]);
    var cube = new THREE.Group();
    var mesh = new THREE.Mesh(boxGeometry, new THREE.MeshLambertMaterial({color: colour}));
    mesh.castShadow = true;
    mesh.userData = {module: m, cube: c & 1 ? 'B' : 'A'};
    cube.add(mesh);
    cube.add(new THREE.LineSegments(edgeGeometry, new THREE.LineBasicMaterial({color: colour.clone().multiplyScalar(0.55)})));
    if ((c & 1) === 0) {
      // the hinge axis is cube A's y axis through the face A shares with B
      var hinge = new THREE.Mesh(hingeGeometry, hingeMaterial);  // a cylinder lies along y already
      hinge.position.set(edge / 2, 0, 0);
      cube.add(hinge);
      hinges.push(hinge);
    }
    robot.add(cube);
    cubes.push(cube);
    meshes.push(mesh);
  }

  // --- the camera looks at the robot from the front left, a little above ----------------
  var start = new THREE.Box3();
  for (c = 0; c < ncube; ++c) start.expandByPoint(pos(0, c));
  var radius = start.getSize(new THREE.Vector3()).length() / 2 + edge;
  var distance = 1.25 * radius / Math.sin(camera.fov / 2 * Math.PI / 180);
  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.target.copy(start.getCenter(new THREE.Vector3()));
  camera.position.copy(controls.target).add(new THREE.Vector3(0.55, -0.75, 0.42).normalize().multiplyScalar(distance));
  camera.near = distance / 100;
  camera.far = distance * 20 + size * 2;
  controls.maxPolarAngle = Math.PI / 2 - 0.02;  // stay above the ground
  controls.update();
  var followed = com(0);

  // the timed phase starts at the first frame at or after the settle time
  var first = 0;
  while (first < nframe - 1 && E.times[first] < E.settle - 1e-9) ++first;

  var slider = document.getElementById('slider');
  var clock = document.getElementById('clock');
  var shown = document.getElementById('distance');
  var phase = document.getElementById('phase');
  var follow = document.getElementById('follow');
  slider.max = String(nframe - 1);
  var frame = 0;

  function pose(k) {
    for (var c = 0; c < ncube; ++c) {
      var i = (k * ncube + c) * 7;
      cubes[c].position.set(E.poses[i], E.poses[i + 1], E.poses[i + 2]);
      cubes[c].quaternion.set(E.poses[i + 3], E.poses[i + 4], E.poses[i + 5], E.poses[i + 6]).normalize();
    }
    var now = com(k);
    if (follow.checked) {
      // the camera keeps its offset to the centre of mass, which may still be orbited
      var shift = new THREE.Vector3(now.x - followed.x, now.y - followed.y, 0);
      controls.target.add(shift);
      camera.position.add(shift);
      controls.update();
    }
    followed = now;
    var lit = now.clone();
    sun.position.set(lit.x - 0.27 * 4 * radius, lit.y - 0.58 * 4 * radius, 0.77 * 4 * radius);
    sun.target.position.copy(lit);
    var s = sun.shadow.camera;
    s.left = s.bottom = -2 * radius;
    s.right = s.top = 2 * radius;
    s.near = 0.1 * radius;
    s.far = 12 * radius;
    s.updateProjectionMatrix();
    var from = com(first);
    var d = k < first ? 0 : Math.hypot(now.x - from.x, now.y - from.y);
    clock.textContent = 't = ' + E.times[k].toFixed(2) + ' s';
    shown.textContent = 'distance ' + d.toFixed(3) + ' m';
    phase.textContent = k < first ? 'settling' : '';
  }

  function resize() {
    var w = Math.max(1, view.clientWidth), h = Math.max(1, view.clientHeight);
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  function draw() { renderer.render(scene, camera); }
  function show(k) {
    frame = Math.max(0, Math.min(nframe - 1, k));
    slider.value = String(frame);
    pose(frame);
    draw();
  }

  // --- playback ------------------------------------------------------------------------
  var playing = false, last = null, clockTime = E.times[0];
  var button = document.getElementById('play');
  var speed = document.getElementById('speed');
  function setPlaying(on) {
    playing = on;
    button.textContent = on ? 'Pause' : 'Play';
    last = null;
    clockTime = E.times[frame];
    if (on) requestAnimationFrame(tick);
  }
  function tick(now) {
    if (!playing) return;
    if (last !== null) clockTime += (now - last) / 1000 * Number(speed.value);
    last = now;
    var k = Math.floor((clockTime - E.times[0]) * E.fps + 1e-6);
    if (k >= nframe) { k = 0; clockTime = E.times[0]; }
    if (k !== frame) show(k);
    requestAnimationFrame(tick);
  }
  button.addEventListener('click', function () { setPlaying(!playing); });
  slider.addEventListener('input', function () { show(Number(slider.value)); clockTime = E.times[frame]; });
  follow.addEventListener('change', function () { followed = com(frame); });
  controls.addEventListener('change', draw);
  window.addEventListener('resize', function () { resize(); draw(); });

  // --- the module under the pointer ----------------------------------------------------
  var raycaster = new THREE.Raycaster();
  var tip = document.getElementById('tip');
  function pick(clientX, clientY) {
    var r = renderer.domElement.getBoundingClientRect();
    var p = new THREE.Vector2((clientX - r.left) / r.width * 2 - 1, -(clientY - r.top) / r.height * 2 + 1);
    raycaster.setFromCamera(p, camera);
    var hit = raycaster.intersectObjects(meshes, false)[0];
    return hit ? hit.object.userData : null;
  }
  renderer.domElement.addEventListener('mousemove', function (e) {
    var hit = pick(e.clientX, e.clientY);
    if (!hit) { tip.style.display = 'none'; return; }
    tip.textContent = E.modules[hit.module] + ' (' + E.kinds[hit.module] + ', cube ' + hit.cube + ')';
    tip.style.left = (e.clientX + 14) + 'px';
    tip.style.top = (e.clientY + 10) + 'px';
    tip.style.display = 'block';
  });
  renderer.domElement.addEventListener('mouseleave', function () { tip.style.display = 'none'; });

  resize();
  var at = /^#t=([0-9.]+)$/.exec(hash);
  if (selftest || at) {
    show(at ? Math.round((Number(at[1]) - E.times[0]) * E.fps) : 0);
    setPlaying(false);
  } else {
    show(0);
    setPlaying(true);
  }
  if (!selftest) return;

  // --- self-test: what the canvas shows, read back from WebGL ----------------------------
  var gl = renderer.getContext();
  var W = renderer.domElement.width, H = renderer.domElement.height;
  function pixels() {
    draw();
    var out = new Uint8Array(W * H * 4);
    gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, out);
    return out;
  }
  function differing(a, b) {
    var n = 0;
    for (var i = 0; i < a.length; i += 4)
      if (Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]) > 24) ++n;
    return n;
  }
  // the robot's pixels: those that change when the robot is hidden; of them, the grey ones
  // (every module colour is a neutral grey, lit by white light)
  function robotPixels() {
    var withRobot = pixels();
    robot.visible = false;
    var without = pixels();
    robot.visible = true;
    var n = 0, grey = 0;
    for (var i = 0; i < withRobot.length; i += 4) {
      var r = withRobot[i], g = withRobot[i + 1], b = withRobot[i + 2];
      if (Math.abs(r - without[i]) + Math.abs(g - without[i + 1]) + Math.abs(b - without[i + 2]) <= 24) continue;
      ++n;
      if (Math.max(r, g, b) - Math.min(r, g, b) <= 16) ++grey;
    }
    return {all: n, grey: grey, picture: withRobot};
  }
  var before = robotPixels();
  var background = 0;
  for (var i = 0; i < before.picture.length; i += 4)
    if (Math.abs(before.picture[i] - 0xee) + Math.abs(before.picture[i + 1] - 0xf1) + Math.abs(before.picture[i + 2] - 0xf4) <= 6) ++background;
  // the module under each cube's centre, through the same picking the pointer uses
  var picks = 0, tipText = '';
  var rect = renderer.domElement.getBoundingClientRect();
  for (c = 0; c < ncube; ++c) {
    var p = cubes[c].position.clone().project(camera);
    var x = rect.left + (p.x + 1) / 2 * rect.width, y = rect.top + (1 - p.y) / 2 * rect.height;
    var hit = pick(x, y);
    if (hit && hit.module === c >> 1) ++picks;
    if (c === 0) {
      renderer.domElement.dispatchEvent(new MouseEvent('mousemove', {clientX: x, clientY: y, bubbles: true}));
      tipText = tip.style.display === 'block' ? tip.textContent : '';
    }
  }
  // a later time, set through the slider as a person would
  var later = Math.max(0, Math.round(nframe * 0.75) - 1);
  slider.value = String(later);
  slider.dispatchEvent(new Event('input'));
  var after = robotPixels();
  report({
    ok: true, width: W, height: H, frames: nframe, cubes: ncube, background: background,
    robot_before: before.all, grey_before: before.grey, robot_after: after.all, grey_after: after.grey,
    changed: differing(before.picture, after.picture), later_frame: frame, clock: clock.textContent,
    distance: shown.textContent, picks: picks, tip: tipText, errors: errors
  });
})();
