// The gallery page's browser test (scripts/test-gallery-browser loads it first in index.html):
// records every error and console.error, and once the page has loaded checks the search box,
// the video loops and every 3D viewer — pixels drawn, and changed by a drag of the mouse — and
// writes the results as JSON into <pre id="og-selftest">.
(function () {
  'use strict';
  const errors = [];
  window.addEventListener('error', function (e) { errors.push(String(e.message)); });
  const consoleError = console.error;
  console.error = function () {
    errors.push(Array.from(arguments).join(' '));
    consoleError.apply(console, arguments);
  };

  function ink(p) {  // pixels that are not the white background
    let n = 0;
    for (let i = 0; i < p.length; i += 4) if (p[i] < 240 || p[i + 1] < 240 || p[i + 2] < 240) n += 1;
    return n;
  }
  function changed(a, b) {
    let n = 0;
    for (let i = 0; i < a.length; i += 4) if (a[i] !== b[i] || a[i + 1] !== b[i + 1] || a[i + 2] !== b[i + 2]) n += 1;
    return n;
  }
  function sleep(ms) { return new Promise(function (r) { setTimeout(r, ms); }); }
  async function until(condition, ms) {
    for (let t = 0; t < ms; t += 50) {
      if (condition()) return true;
      await sleep(50);
    }
    return condition();
  }
  function drag(canvas) {  // OrbitControls of three.js r111 listen to mouse events
    const r = canvas.getBoundingClientRect();
    const x = r.left + r.width / 2, y = r.top + r.height / 2;
    canvas.dispatchEvent(new MouseEvent('mousedown', { clientX: x, clientY: y, button: 0, bubbles: true }));
    for (let i = 1; i <= 10; i += 1)
      document.dispatchEvent(new MouseEvent('mousemove', { clientX: x + 9 * i, clientY: y + 4 * i, bubbles: true }));
    document.dispatchEvent(new MouseEvent('mouseup', { clientX: x + 90, clientY: y + 40, button: 0, bubbles: true }));
  }
  function visible() {
    return Array.from(document.querySelectorAll('.card')).filter(function (c) { return !c.hidden; }).map(function (c) { return c.id; });
  }

  window.addEventListener('load', async function () {
    const result = { errors: errors, cards: document.querySelectorAll('.card').length, search: {}, videos: [], viewers: [] };
    const gallery = window.ogGallery;
    const search = document.getElementById('search');
    for (const words of ['circumference', 'nothing-is-called-this', '']) {
      search.value = words;
      search.dispatchEvent(new Event('input'));
      result.search[words] = visible();
    }
    for (const video of Array.from(document.querySelectorAll('video'))) {
      await until(function () { return video.readyState >= 2 || video.error; }, 8000);
      result.videos.push({ src: video.getAttribute('src'), readyState: video.readyState, width: video.videoWidth,
                           error: video.error ? video.error.code : 0 });
    }
    for (const viewer of gallery ? gallery.viewers : []) {
      viewer.element.scrollIntoView();
      // Chromium's virtual time runs ahead of the model's real-time load from file://: allow it
      // most of the fixture page's 30 s budget.
      if (!await until(function () { return viewer.ready; }, 20000)) {
        result.viewers.push({ name: viewer.name, ready: false });
        continue;
      }
      const before = viewer.pixels();
      drag(viewer.renderer.domElement);
      viewer.render();
      const after = viewer.pixels();
      result.viewers.push({ name: viewer.name, ready: true, pixels: before.length / 4, ink: ink(before),
                            changed: changed(before, after) });
    }
    const out = document.createElement('pre');
    out.id = 'og-selftest';
    out.textContent = JSON.stringify(result);
    document.body.appendChild(out);
  });
})();
