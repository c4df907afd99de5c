// Draws every <div data-chart="NAME"> of the report with the Vega spec window.VSGRASP_CHARTS[NAME]
// (report_files/charts.js) as SVG; when all are drawn, <body data-charts="rendered"> (or "failed", with
// the error on the console).
(function () {
  'use strict';
  var specs = window.VSGRASP_CHARTS || {};
  var drawn = [];
  document.querySelectorAll('[data-chart]').forEach(function (node) {
    var name = node.getAttribute('data-chart');
    if (!specs[name]) {
      drawn.push(Promise.reject(new Error('no chart spec named ' + name)));
      return;
    }
    var view = new vega.View(vega.parse(specs[name]), {
      renderer: 'svg', container: node, hover: true, logLevel: vega.Warn
    });
    drawn.push(view.runAsync());
  });
  Promise.all(drawn).then(function () {
    document.body.setAttribute('data-charts', 'rendered');
  }, function (error) {
    console.error('vsgrasp report: a chart failed: ' + error);
    document.body.setAttribute('data-charts', 'failed');
  });
})();
