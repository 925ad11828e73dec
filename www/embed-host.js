// For pages that embed Relativistic Springs widgets in iframes (course notes, www/embed-demo.html):
// sizes each iframe to the height its widget reports with postMessage. A plain script with no
// imports, so a host page can load it with <script src=".../www/embed-host.js" defer></script>.
(function () {
  "use strict";
  var TYPE = "relativistic-springs:height";
  var MAX_HEIGHT = 20000;

  window.addEventListener("message", function (event) {
    var data = event.data;
    if (!data || data.type !== TYPE) return;
    var height = Number(data.height);
    if (!(height > 0 && height <= MAX_HEIGHT)) return;
    // Only the iframe the message came from is resized: the source must be one of ours.
    var frames = document.getElementsByTagName("iframe");
    for (var i = 0; i < frames.length; i += 1) {
      if (frames[i].contentWindow === event.source) {
        frames[i].style.height = Math.ceil(height) + "px";
        frames[i].dataset.reportedHeight = String(Math.ceil(height));
      }
    }
  });
})();
