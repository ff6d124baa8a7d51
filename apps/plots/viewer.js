// The whip viewer's page script (apps/plots/viewer.html, filled in by whip_viewer.py).
// State for scripts: window.whipViewer = {time, sample, tip, tStar, LStar, playing, speed, slowFactor,
// webgl, seek(t), play(), pause()}; FILE.html#t=T (or #t=star) opens at time T (t*). The 3-D view needs WebGL; without it the clock, the scrubber
// and the state still work, and the page says the view is off.
(function () {
  "use strict";
  var data = JSON.parse(document.getElementById("whip-data").textContent);
  var t = data.t, n = t.length, nPoints = data.points[0].length / 3;
  var TRACE_S = 0.25, HOLD_STAR_S = 0.8;
  var el = function (id) { return document.getElementById(id); };

  // The scene's size: the radius of the box around every point and the target.
  var lo = data.target.slice(), hi = data.target.slice();
  data.points.forEach(function (row) {
    for (var i = 0; i < row.length; ++i) { lo[i % 3] = Math.min(lo[i % 3], row[i]); hi[i % 3] = Math.max(hi[i % 3], row[i]); }
  });
  var centre = [0, 1, 2].map(function (c) { return (lo[c] + hi[c]) / 2; });
  var radius = Math.max(0.1, 0.5 * Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]));

  var state = {
    time: t[0], sample: 0, tip: [0, 0, 0], tStar: data.t_star, LStar: data.L_star, samples: n,
    playing: false, speed: 0.25, autoSlow: true, slowFactor: 1 / 0.25, webgl: false
  };
  window.whipViewer = state;

  // The last sample at or before `time` (clamped to the record).
  function sampleAt(time) {
    if (!(time > t[0])) return 0;
    if (time >= t[n - 1]) return n - 1;
    var a = 0, b = n - 1;
    while (b - a > 1) {
      var m = (a + b) >> 1;
      if (t[m] <= time + 1e-12) a = m; else b = m;
    }
    return a;
  }
  function point(k, i) { var r = data.points[k]; return [r[3 * i], r[3 * i + 1], r[3 * i + 2]]; }
  var kStar = sampleAt(data.t_star);

  var view = null;
  try {
    view = makeView();
    state.webgl = true;
  } catch (e) {
    state.webglError = String(e && e.message || e);
    var off = document.createElement("div");
    off.id = "nowebgl";
    off.textContent = "The 3-D view needs WebGL (" + state.webglError + "); the clock, the scrubber and the state still work.";
    el("view").appendChild(off);
  }

  function makeView() {
    if (!window.WebGLRenderingContext) throw new Error("this browser has no WebGL");
    var renderer = new THREE.WebGLRenderer({ antialias: true });  // throws when no context can be made
    var box = el("view");
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setSize(box.clientWidth, box.clientHeight);
    renderer.setClearColor(0xfafafa);
    box.appendChild(renderer.domElement);
    var scene = new THREE.Scene();
    scene.add(new THREE.AmbientLight(0xffffff, 0.6));
    var sun = new THREE.DirectionalLight(0xffffff, 0.6);
    sun.position.set(1, -2, 3);
    scene.add(sun);
    var camera = new THREE.PerspectiveCamera(35, box.clientWidth / box.clientHeight, radius / 100, radius * 100);
    camera.up.set(0, 0, 1);  // world z is up
    var c = new THREE.Vector3(centre[0], centre[1], centre[2]);
    var eye = data.spatial ? new THREE.Vector3(1.2, -2.2, 1.0) : new THREE.Vector3(0, -2.7, 0);
    camera.position.copy(c).add(eye.multiplyScalar(radius));
    var controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.target.copy(c);
    controls.update();
    scene.add(new THREE.AxesHelper(radius * 0.15));
    var floor = new THREE.GridHelper(2 * radius, 20, 0xbbbbbb, 0xdddddd);  // the x-y plane under everything
    floor.rotation.x = Math.PI / 2;
    floor.position.set(centre[0], centre[1], lo[2]);
    scene.add(floor);

    var sphere = function (r, colour) {
      var m = new THREE.Mesh(new THREE.SphereBufferGeometry(r, 16, 12), new THREE.MeshPhongMaterial({ color: colour }));
      scene.add(m);
      return m;
    };
    var s = radius / 60;
    var joints = [sphere(1.6 * s, 0x555555), sphere(1.4 * s, 0x555555), sphere(1.2 * s, 0x555555)];
    var segments = [0, 1].map(function () {
      var m = new THREE.Mesh(new THREE.CylinderBufferGeometry(s, s, 1, 12), new THREE.MeshPhongMaterial({ color: 0x777777 }));
      scene.add(m);
      return m;
    });
    var target = sphere(1.5 * s, 0xe03131);
    target.material.transparent = true;
    target.material.opacity = 0.45;
    target.position.set(data.target[0], data.target[1], data.target[2]);
    var starTip = sphere(1.1 * s, 0xf08c00);
    var pStar = point(kStar, nPoints - 1);
    starTip.position.set(pStar[0], pStar[1], pStar[2]);
    var line = function (count, material) {
      var g = new THREE.BufferGeometry();
      g.setAttribute("position", new THREE.BufferAttribute(new Float32Array(3 * count), 3));
      var l = new THREE.Line(g, material);
      l.frustumCulled = false;
      scene.add(l);
      return l;
    };
    var whip = line(nPoints - 2, new THREE.LineBasicMaterial({ color: 0x8b4513 }));
    var nodeGeometry = new THREE.BufferGeometry();
    nodeGeometry.setAttribute("position", whip.geometry.getAttribute("position"));
    var nodes = new THREE.Points(nodeGeometry, new THREE.PointsMaterial({ color: 0x8b4513, size: 2.5 * s }));
    nodes.frustumCulled = false;
    scene.add(nodes);
    var dt = n > 1 ? (t[n - 1] - t[0]) / (n - 1) : 1;
    var traceCount = Math.max(2, Math.round(TRACE_S / dt) + 1);
    var trace = line(traceCount, new THREE.LineBasicMaterial({ vertexColors: THREE.VertexColors }));
    trace.geometry.setAttribute("color", new THREE.BufferAttribute(new Float32Array(3 * traceCount), 3));
    window.addEventListener("resize", function () {
      camera.aspect = box.clientWidth / box.clientHeight;
      camera.updateProjectionMatrix();
      renderer.setSize(box.clientWidth, box.clientHeight);
    });
    return { renderer: renderer, scene: scene, camera: camera, controls: controls, joints: joints, segments: segments,
             whip: whip, nodes: nodes, trace: trace, traceCount: traceCount };
  }

  function placeSegment(mesh, a, b) {
    var pa = new THREE.Vector3(a[0], a[1], a[2]), pb = new THREE.Vector3(b[0], b[1], b[2]);
    var d = pb.clone().sub(pa), len = d.length();
    mesh.position.copy(pa).add(pb).multiplyScalar(0.5);
    mesh.scale.set(1, Math.max(len, 1e-9), 1);
    if (len > 0) mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), d.divideScalar(len));
  }

  function drawScene(k) {
    var v = view, i;
    for (i = 0; i < 3; ++i) { var p = point(k, i); v.joints[i].position.set(p[0], p[1], p[2]); }
    placeSegment(v.segments[0], point(k, 0), point(k, 1));
    placeSegment(v.segments[1], point(k, 1), point(k, 2));
    var w = v.whip.geometry.getAttribute("position");
    for (i = 2; i < nPoints; ++i) w.setXYZ(i - 2, data.points[k][3 * i], data.points[k][3 * i + 1], data.points[k][3 * i + 2]);
    w.needsUpdate = true;
    var tr = v.trace.geometry.getAttribute("position"), col = v.trace.geometry.getAttribute("color");
    var first = Math.max(0, k - v.traceCount + 1), count = k - first + 1;
    for (i = 0; i < count; ++i) {
      var q = point(first + i, nPoints - 1), fade = count > 1 ? i / (count - 1) : 1;
      tr.setXYZ(i, q[0], q[1], q[2]);
      col.setXYZ(i, 1 - fade * (1 - 0.11), 1 - fade * (1 - 0.49), 1 - fade * (1 - 0.84));  // white to #1c7ed6
    }
    tr.needsUpdate = true;
    col.needsUpdate = true;
    v.trace.geometry.setDrawRange(0, count);
    v.renderer.render(v.scene, v.camera);
  }

  // Shows sample k: the state, the clock, the scrubber and (with WebGL) the scene.
  function show(k, note) {
    state.sample = k;
    state.time = t[k];
    state.tip = point(k, nPoints - 1);
    var d = Math.hypot(state.tip[0] - data.target[0], state.tip[1] - data.target[1], state.tip[2] - data.target[2]);
    el("clock").textContent = "t = " + t[k].toFixed(4) + " s   tip to target " + d.toFixed(4) + " m   |v_tip| " +
      data.tip_speed[k].toFixed(2) + " m/s" + (k === kStar ? "   \u2190 t* (closest approach)" : "");
    el("note").textContent = note || "";
    el("scrub").value = t[k];
    if (view) drawScene(k);
  }

  function seek(time) {
    state.clock = Math.min(Math.max(+time, t[0]), t[n - 1]);
    show(sampleAt(state.clock), sampleAt(state.clock) === kStar ? starNote() : "");
    return state.time;
  }
  function starNote() { return "t* = " + data.t_star.toFixed(4) + " s: L* = " + data.L_star.toFixed(4) + " m"; }
  function play() {
    if (state.clock >= t[n - 1]) state.clock = t[0];
    state.playing = true;
    state.last = null;
    el("play").textContent = "pause";
  }
  function pause() { state.playing = false; el("play").textContent = "play"; }
  state.seek = seek;
  state.play = play;
  state.pause = pause;

  // One display frame of playback: the clock advances by the wall time x speed, less while the tip
  // moves faster than `radius` per wall second (auto slow-down), and stops for HOLD_STAR_S at t*.
  function advance(wall) {
    var k = state.sample, rate = state.speed;
    var limit = radius / Math.max(data.tip_speed[k], 1e-9);
    if (state.autoSlow && limit < rate) rate = limit;
    state.slowFactor = 1 / rate;
    if (state.holdUntil) {
      if (wall < state.holdUntil) return;
      state.holdUntil = 0;
    }
    var step = Math.min(0.1, (wall - state.last) / 1000) * rate, next = state.clock + step;
    if (state.clock < data.t_star && next >= data.t_star) {
      state.clock = data.t_star;
      state.holdUntil = wall + 1000 * HOLD_STAR_S;
      show(kStar, starNote() + "  (held " + HOLD_STAR_S + " s)");
      return;
    }
    state.clock = Math.min(next, t[n - 1]);
    var note = rate < state.speed ? "slow motion: 1/" + Math.round(1 / rate) + " of real time (the tip is fast)" :
      "1/" + Math.round(1 / rate) + " of real time";
    show(sampleAt(state.clock), note);
    if (state.clock >= t[n - 1]) pause();
  }
  function tick(wall) {
    if (state.playing) {
      if (state.last !== null) advance(wall);
      state.last = wall;
    } else if (view) {
      view.renderer.render(view.scene, view.camera);  // orbiting while paused
    }
    window.requestAnimationFrame(tick);
  }

  var scrub = el("scrub");
  scrub.min = t[0];
  scrub.max = t[n - 1];
  scrub.step = "any";
  el("star-mark").style.left = (100 * (data.t_star - t[0]) / Math.max(t[n - 1] - t[0], 1e-12)) + "%";
  scrub.addEventListener("input", function () { pause(); seek(+scrub.value); });
  el("play").addEventListener("click", function () { if (state.playing) pause(); else play(); });
  el("to-star").addEventListener("click", function () { pause(); seek(data.t_star); });
  el("speed").addEventListener("change", function () { state.speed = +el("speed").value; });
  el("auto-slow").addEventListener("change", function () { state.autoSlow = el("auto-slow").checked; });
  el("title").textContent = data.title;
  // FILE.html#t=1.2 opens at t = 1.2 s, FILE.html#t=star at t*.
  var start = /[#&]t=([^&]+)/.exec(window.location.hash);
  state.clock = t[0];
  if (start) seek(start[1] === "star" ? data.t_star : +start[1]); else show(0);
  window.requestAnimationFrame(tick);
})();
