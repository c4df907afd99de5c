"""Vega for a page opened from disk: one script made of Debian's libjs-vega modules.

Debian ships Vega as separate UMD modules (/usr/share/javascript/vega/vega-*.js) and no single bundle. Their
browser-global branch gives each module a fresh `vega` object (so they cannot be stacked with <script>
tags), and ES modules do not load from file://. The script written here wraps each module's text in a
function that receives `exports`, `module` and `require` (so each takes its CommonJS branch), registers it
by name, and then builds `window.vega` the way the `vega` package's index does: every module's exports in
one object, and the transforms registered with the dataflow."""

from __future__ import annotations

import gzip
import os
import re
from typing import List

VEGA_DIR = os.environ.get("VSGRASP_VEGA_DIR", "/usr/share/javascript/vega")
CHANGELOG = "/usr/share/doc/libjs-vega/changelog.Debian.gz"
TOPOJSON = "/usr/share/javascript/topojson-client/topojson-client.js"

# module name -> file under VEGA_DIR, in an order where each comes after the modules it requires
MODULES = [
    ("vega-util", "vega-util.js"),
    ("topojson-client", TOPOJSON),
    ("vega-time", "vega-time.js"),
    ("vega-format", "vega-format.js"),
    ("vega-loader", "vega-loader.browser.js"),
    ("vega-dataflow", "vega-dataflow.js"),
    ("vega-canvas", "vega-canvas.browser.js"),
    ("vega-scale", "vega-scale.js"),
    ("vega-scenegraph", "vega-scenegraph.js"),
    ("vega-expression", "vega-expression.js"),
    ("vega-selections", "vega-selection.js"),
    ("vega-statistics", "vega-statistics.js"),
    ("vega-functions", "vega-functions.js"),
    ("vega-runtime", "vega-runtime.js"),
    ("vega-view", "vega-view.js"),
    ("vega-event-selector", "vega-event-selector.js"),
    ("vega-parser", "vega-parser.js"),
    ("vega-transforms", "vega-transforms.js"),
    ("vega-view-transforms", "vega-view-transforms.js"),
    ("vega-encode", "vega-encode.js"),
]
TRANSFORM_MODULES = ["vega-transforms", "vega-view-transforms", "vega-encode"]

LOADER = """// Vega %(version)s from Debian's libjs-vega modules, joined by vsgrasp's report (vega_bundle.py)
(function () {
  var bodies = {}, cache = {};
  function require(name) {
    if (cache[name]) return cache[name].exports;
    if (!bodies[name]) throw new Error('vega bundle: no module ' + name);
    var module = (cache[name] = {exports: {}});
    bodies[name].call(window, module.exports, module, require);
    return module.exports;
  }
%(bodies)s
  var vega = {version: '%(version)s'};
  [%(names)s].forEach(function (name) { Object.assign(vega, require(name)); });
  [%(transforms)s].forEach(function (name) {
    Object.assign(require('vega-dataflow').transforms, require(name));
  });
  window.vega = vega;
})();
"""


class MissingVega(Exception):
    """libjs-vega is not installed (or a module file is missing)."""


def _module_path(file: str) -> str:
    return file if os.path.isabs(file) else os.path.join(VEGA_DIR, file)


def vega_version() -> str:
    """The Debian package's version of Vega (its changelog's first line, '5.22.1+ds+~3.1.0-4' gives
    '5.22.1'); '' when it cannot be read."""
    try:
        with gzip.open(CHANGELOG, "rt", encoding="utf-8") as f:
            first = f.readline()
    except OSError:
        return ""
    match = re.match(r"\S+ \((\d+(?:\.\d+)*)", first)
    return match.group(1) if match else ""


def vega_script() -> str:
    """The joined script's text; raises MissingVega naming the file that is missing."""
    bodies: List[str] = []
    for name, file in MODULES:
        path = _module_path(file)
        try:
            with open(path, encoding="utf-8") as f:
                text = f.read()
        except OSError as e:
            raise MissingVega(f"{path}: {e.strerror}") from None
        text = re.sub(r"^//# sourceMappingURL=.*$", "", text, flags=re.M)  # no map to fetch
        bodies.append(f"  bodies['{name}'] = function (exports, module, require) {{\n{text}\n  }};")
    quoted = ", ".join(f"'{name}'" for name, _ in MODULES if name != "topojson-client")
    return LOADER % {
        "version": vega_version() or "5",
        "bodies": "\n".join(bodies),
        "names": quoted,
        "transforms": ", ".join(f"'{name}'" for name in TRANSFORM_MODULES),
    }
