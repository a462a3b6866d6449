// The page's side of the lab (linked in front of the module with --pre-js): the status element,
// downloads of what the lab exports, and policy files from the file picker or a drop, written
// into the module's file system and handed to crawlerlab_web_open_policy.
Module.crawlerlab = {
  setStatus: function (text) {
    var el = document.getElementById('status');
    if (el) el.textContent = text;
  },
  download: function (path) {
    var data = FS.readFile(path);
    var name = path.split('/').pop();
    var type = name.endsWith('.png') ? 'image/png' : name.endsWith('.json') ? 'application/json' : 'application/octet-stream';
    var url = URL.createObjectURL(new Blob([data], { type: type }));
    var a = document.createElement('a');
    a.href = url;
    a.download = name;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(function () { URL.revokeObjectURL(url); }, 60000);
  },
  openFile: function (file) {
    file.arrayBuffer().then(function (buffer) {
      try { FS.mkdir('/uploads'); } catch (e) { /* already there */ }
      var path = '/uploads/' + file.name.replace(/[^A-Za-z0-9._-]/g, '_');
      FS.writeFile(path, new Uint8Array(buffer));
      Module.ccall('crawlerlab_web_open_policy', null, ['string'], [path]);
    });
  },
  openPicker: function () {
    var input = document.getElementById('policy-file');
    if (input) input.click();
  },
};

Module.preRun = Module.preRun || [];
Module.preRun.push(function () {
  var input = document.getElementById('policy-file');
  if (input) {
    input.addEventListener('change', function () {
      if (input.files.length) Module.crawlerlab.openFile(input.files[0]);
      input.value = '';
    });
  }
  // Touches: emscripten's GLFW presses the mouse button on a touch but leaves the cursor where
  // the mouse last was (Browser.calculateMouseEvent reads no position from a touch event), so a
  // tap would click somewhere else. Before its listeners (capturing, registered earlier), the
  // touch moves the cursor to where the finger is; and the browser's own mouse events that
  // follow a tap are cancelled, or they would click a second time and undo the first.
  var canvas = Module.canvas;
  ['touchstart', 'touchmove'].forEach(function (type) {
    canvas.addEventListener(type, function (e) {
      var t = e.changedTouches[0];
      if (t) canvas.dispatchEvent(new MouseEvent('mousemove', { clientX: t.clientX, clientY: t.clientY,
                                                               screenX: t.screenX, screenY: t.screenY }));
      e.preventDefault();
    }, { capture: true, passive: false });
  });
  ['touchend', 'touchcancel'].forEach(function (type) {
    canvas.addEventListener(type, function (e) { e.preventDefault(); }, { capture: true, passive: false });
  });
  window.addEventListener('dragover', function (e) { e.preventDefault(); });
  window.addEventListener('drop', function (e) {
    e.preventDefault();
    if (e.dataTransfer && e.dataTransfer.files.length) Module.crawlerlab.openFile(e.dataTransfer.files[0]);
  });
});
