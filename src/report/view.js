// The interactive 3D view of report.html (issue #14), inlined by
// src/report/html.rs. It only draws: every pose comes from the JSON in
// the JSON element #view-data, computed exactly in Rust and rounded there.
// No network, no library: a canvas with a perspective projection, rotated
// by pointer (mouse, pen and touch) drags.
(function () {
  'use strict';
  var D = JSON.parse(document.getElementById('view-data').textContent);
  var cv = document.getElementById('view-canvas');
  var ctx = cv.getContext('2d');
  var info = {
    motion: document.getElementById('view-motion'),
    param: document.getElementById('view-param'),
    theta: document.getElementById('view-theta'),
    name: document.getElementById('view-name'),
    coin: document.getElementById('view-coincident')
  };
  var state = { yaw: -0.55, pitch: 0.35, pose: null, extent: 1.8, hl: -1 };
  // The half-sizes of the faint outline: a box's, or the cube [-1, 1]^3.
  var H = D.half || [1, 1, 1];
  // A mechanism that is not a box has no outline (D.no_outline), and Q's
  // edges of their own where Q has another number of vertices (D.q_edges).
  var outline = !D.no_outline;
  var QE = D.q_edges || D.edges;
  // The colour of each pair of edges, read from the legend (one source).
  var pairColour = D.pairs.map(function (_, i) {
    var el = document.querySelector('#view-pairs [data-pair="' + i + '"]');
    return el ? el.style.borderColor : '#1f77b4';
  });
  function norm(v) { return Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
  // The largest distance from the centre of P, the outline and Q over a
  // motion (or a pose): the scale of the drawing, fixed while a slider
  // moves, so that the frames fill the canvas whatever the rotation.
  function extent(poses) {
    var m = outline ? norm(H) : 0;
    D.p.forEach(function (v) { m = Math.max(m, norm(v)); });
    poses.forEach(function (p) {
      p.q.forEach(function (v) { m = Math.max(m, norm(v)); });
      (p.lines || []).forEach(function (l) { m = Math.max(m, norm(l[0]), norm(l[1])); });
    });
    return m;
  }
  D.motions.forEach(function (m) { m.extent = extent(m.samples); });
  D.poses.forEach(function (p) { p.extent = extent([p]); });

  function rotate(p) {
    var cy = Math.cos(state.yaw), sy = Math.sin(state.yaw);
    var x = cy * p[0] - sy * p[1], y = sy * p[0] + cy * p[1], z = p[2];
    var cp = Math.cos(state.pitch), sp = Math.sin(state.pitch);
    return [x, cp * y - sp * z, sp * y + cp * z];
  }
  function project(p) {
    var r = rotate(p), f = state.dist / (state.dist + r[1]);
    return [cv.width / 2 + state.s * f * r[0], cv.height / 2 - state.s * f * r[2]];
  }
  // The scale that fits every point the current motion (or pose) draws,
  // seen in the current orientation, into the canvas with a small margin:
  // the frames fill the canvas, and the scale stays fixed along a motion.
  function fit() {
    state.dist = 8 * state.extent;
    var bx = 1e-9, bz = 1e-9;
    var corners = [];
    for (var a = 0; outline && a < 8; a++) { corners.push([a & 1 ? H[0] : -H[0], a & 2 ? H[1] : -H[1], a & 4 ? H[2] : -H[2]]); }
    var pts = D.p.concat(corners);
    (state.fit || []).forEach(function (p) {
      pts = pts.concat(p.q);
      (p.lines || []).forEach(function (l) { pts.push(l[0], l[1]); });
    });
    pts.forEach(function (p) {
      var r = rotate(p), f = state.dist / (state.dist + r[1]);
      bx = Math.max(bx, Math.abs(r[0]) * f);
      bz = Math.max(bz, Math.abs(r[2]) * f);
    });
    state.s = Math.min(0.45 * cv.width / bx, 0.45 * cv.height / bz);
  }
  function line(a, b, colour, width, dash) {
    ctx.beginPath();
    ctx.setLineDash(dash || []);
    ctx.strokeStyle = colour;
    ctx.lineWidth = width;
    ctx.moveTo(a[0], a[1]);
    ctx.lineTo(b[0], b[1]);
    ctx.stroke();
    ctx.setLineDash([]);
  }
  function dot(a, r, fill, stroke) {
    ctx.beginPath();
    ctx.arc(a[0], a[1], r, 0, 2 * Math.PI);
    ctx.fillStyle = fill;
    ctx.fill();
    if (stroke) {
      ctx.strokeStyle = stroke;
      ctx.lineWidth = 1.5;
      ctx.stroke();
    }
  }
  function label(a, text, colour, dx, dy) {
    ctx.fillStyle = colour;
    ctx.font = '12px sans-serif';
    ctx.fillText(text, a[0] + dx, a[1] + dy);
  }
  // A short, stable fingerprint of what is drawn (read by the browser test).
  function fingerprint(points) {
    var s = points.map(function (p) { return p[0].toFixed(1) + ',' + p[1].toFixed(1); }).join(';');
    var h = 2166136261;
    for (var i = 0; i < s.length; i++) {
      h ^= s.charCodeAt(i);
      h = Math.imul(h, 16777619) >>> 0;
    }
    return h.toString(16);
  }

  function draw() {
    var pose = state.pose;
    fit();
    ctx.clearRect(0, 0, cv.width, cv.height);
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(0, 0, cv.width, cv.height);
    // The box of the basic position (the corners of P and Q), faint.
    for (var a = 0; outline && a < 8; a++) {
      for (var b = a + 1; b < 8; b++) {
        var ca = [a & 1 ? H[0] : -H[0], a & 2 ? H[1] : -H[1], a & 4 ? H[2] : -H[2]];
        var cb = [b & 1 ? H[0] : -H[0], b & 2 ? H[1] : -H[1], b & 4 ? H[2] : -H[2]];
        var diff = (ca[0] !== cb[0] ? 1 : 0) + (ca[1] !== cb[1] ? 1 : 0) + (ca[2] !== cb[2] ? 1 : 0);
        if (diff === 1) { line(project(ca), project(cb), '#dddddd', 1, [3, 3]); }
      }
    }
    var P = D.p.map(project);
    var Q = pose ? pose.q.map(project) : [];
    D.edges.forEach(function (e) {
      line(P[e[0] - 1], P[e[1] - 1], '#555555', 2);
    });
    QE.forEach(function (e) {
      if (Q.length) { line(Q[e[0] - 1], Q[e[1] - 1], '#c0392b', 2); }
    });
    // Each pair's two edges: the middle third in the pair's colour (the
    // whole edges, thick, for the highlighted pair).
    function mid(a, b, t) { return [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]; }
    D.pairs.forEach(function (pr, i) {
      var hl = state.hl === i, w = hl ? 5 : 3.5, c = pairColour[i];
      var segs = [[P[pr[0] - 1], P[pr[1] - 1]]];
      if (Q.length) { segs.push([Q[pr[2] - 1], Q[pr[3] - 1]]); }
      segs.forEach(function (sg) {
        if (hl) { line(sg[0], sg[1], c, w); } else { line(mid(sg[0], sg[1], 1 / 3), mid(sg[0], sg[1], 2 / 3), c, w); }
      });
    });
    var shown = P.concat(Q);
    if (pose) {
      (pose.lines || []).forEach(function (l) {
        var a = project(l[0]), b = project(l[1]);
        line(a, b, '#8e44ad', 1.5, [6, 4]);
        shown.push(a, b);
      });
      pose.meets.forEach(function (m) {
        var pm = project(m);
        dot(pm, 3.5, '#222222');
        shown.push(pm);
      });
      pose.coincident.forEach(function (c) {
        dot(Q[c[0] - 1], 9, 'rgba(255,215,0,0.55)', '#b8860b');
      });
    }
    P.forEach(function (p, i) { dot(p, 3, '#555555'); label(p, 'P' + (i + 1), '#333333', 6, -6); });
    Q.forEach(function (q, i) { dot(q, 3, '#c0392b'); label(q, 'Q' + (i + 1) + '\u2032', '#c0392b', 6, 14); });
    cv.setAttribute('data-hash', fingerprint(shown) + (state.hl >= 0 ? '-' + state.hl : ''));
    cv.setAttribute('data-pose', pose && pose.name ? pose.name : '');
  }

  function show(pose, motion, sample) {
    state.pose = pose;
    state.extent = motion ? motion.extent : pose.extent;
    state.fit = motion ? motion.samples : [pose];
    info.motion.textContent = motion ? motion.label + ': ' + motion.quaternion : 'pose of the catalog';
    info.param.textContent = sample ? motion.param + ' = ' + sample.p : '\u2014';
    info.theta.textContent = sample ? 'θ = ' + sample.theta.toFixed(2) + '\u00b0' : '\u2014';
    info.name.textContent = pose.name ? pose.name : '(no singular pose)';
    info.coin.textContent = pose.coincident.length
      ? pose.coincident.map(function (c) { return 'Q' + c[0] + '\u2032 = P' + c[1]; }).join(', ')
      : 'none';
    draw();
  }

  var motions = {};
  D.motions.forEach(function (m) { motions[m.id] = m; });
  var sliders = Array.prototype.slice.call(document.querySelectorAll('input[data-motion]'));
  // The readout beside a slider.
  function readout(m, s) {
    var out = document.getElementById('out-' + m.id);
    if (out) { out.textContent = m.param + ' = ' + s.p + ', θ = ' + s.theta.toFixed(2) + '\u00b0' + (s.name ? ' (' + s.name + ')' : ''); }
  }
  // Set the slider of motion `id` to sample `i` and every other slider to
  // its start, so that no slider keeps a stale value; show the sample.
  function setSliders(id, i) {
    sliders.forEach(function (el) {
      var m = motions[el.getAttribute('data-motion')];
      var v = el.getAttribute('data-motion') === id ? i : 0;
      el.value = String(v);
      readout(m, m.samples[Math.max(0, Math.min(m.samples.length - 1, v))]);
    });
  }
  sliders.forEach(function (el) {
    el.addEventListener('input', function () {
      var id = el.getAttribute('data-motion'), m = motions[id];
      var i = Math.max(0, Math.min(m.samples.length - 1, parseInt(el.value, 10) || 0));
      setSliders(id, i);
      show(m.samples[i], m, m.samples[i]);
    });
  });
  var poses = {};
  D.poses.forEach(function (p) { poses[p.name] = p; });
  Array.prototype.forEach.call(document.querySelectorAll('button[data-pose]'), function (el) {
    el.addEventListener('click', function () {
      var p = poses[el.getAttribute('data-pose')];
      if (!p) { return; }
      var m = p.at ? motions[p.at[0]] : null;
      setSliders(m ? p.at[0] : null, m ? p.at[1] : 0);
      if (m) {
        var s = m.samples[p.at[1]];
        show(s, m, s);
      } else {
        show(p, null, null);
      }
    });
  });
  // Hovering a pair of the legend highlights its two edges.
  Array.prototype.forEach.call(document.querySelectorAll('#view-pairs [data-pair]'), function (el) {
    var i = parseInt(el.getAttribute('data-pair'), 10);
    el.addEventListener('mouseenter', function () { state.hl = i; el.className = 'hl'; draw(); });
    el.addEventListener('mouseleave', function () { state.hl = -1; el.className = ''; draw(); });
  });

  // Rotation by dragging (pointer events cover mouse, pen and touch).
  var drag = null;
  function start(x, y) { drag = { x: x, y: y, yaw: state.yaw, pitch: state.pitch }; }
  function move(x, y) {
    if (!drag) { return; }
    state.yaw = drag.yaw + (x - drag.x) * 0.01;
    state.pitch = Math.max(-1.5, Math.min(1.5, drag.pitch + (y - drag.y) * 0.01));
    draw();
  }
  if (window.PointerEvent) {
    cv.addEventListener('pointerdown', function (e) { cv.setPointerCapture(e.pointerId); start(e.clientX, e.clientY); });
    cv.addEventListener('pointermove', function (e) { move(e.clientX, e.clientY); });
    cv.addEventListener('pointerup', function () { drag = null; });
    cv.addEventListener('pointercancel', function () { drag = null; });
  } else {
    cv.addEventListener('mousedown', function (e) { start(e.clientX, e.clientY); });
    window.addEventListener('mousemove', function (e) { move(e.clientX, e.clientY); });
    window.addEventListener('mouseup', function () { drag = null; });
    cv.addEventListener('touchstart', function (e) { var t = e.touches[0]; start(t.clientX, t.clientY); e.preventDefault(); });
    cv.addEventListener('touchmove', function (e) { var t = e.touches[0]; move(t.clientX, t.clientY); e.preventDefault(); });
    cv.addEventListener('touchend', function () { drag = null; });
  }
  if (D.motions.length) {
    show(D.motions[0].samples[0], D.motions[0], D.motions[0].samples[0]);
  } else if (D.poses.length) {
    show(D.poses[0], null, null);
  }
})();
