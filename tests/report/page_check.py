"""Opens a report page in headless Chromium and lists what is wrong with it:

- a console error (browser log level SEVERE: a script error, a resource that failed to load),
- a failed request (performance log Network.loadingFailed: a missing file, a blocked load),
- an <img> that did not load or is broken (not complete, or naturalWidth 0), a <video> with an error,
- the charts not drawn (render.js sets <body data-charts="rendered">),
- a heat-map square whose numbers (rate, Wilson interval, successes/episodes) differ from bench.json's.

    python3 page_check.py DIR/report.html [DIR/bench.json]     (exit 1 and one line per problem)
"""

from __future__ import annotations

import json
import os
import re
import sys
import time
from typing import Any, Dict, List, Tuple

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "assets", "report"))
import headless_browser  # noqa: E402

PAGE_SETTLED = """
  const images = Array.from(document.images).every(i => i.complete);
  const videos = Array.from(document.querySelectorAll('video')).every(v => v.readyState >= 1 || v.error);
  return document.body.getAttribute('data-charts') !== null && images && videos;"""

PAGE_STATE = """
  return {
    charts: document.body.getAttribute('data-charts'),
    images: Array.from(document.images).map(i => ({src: i.getAttribute('src'), complete: i.complete,
                                                    width: i.naturalWidth})),
    videos: Array.from(document.querySelectorAll('video')).map(v => ({src: v.getAttribute('src'),
        ready: v.readyState, error: v.error ? v.error.code + ' ' + (v.error.message || '') : null})),
    heatmap: Array.from(document.querySelectorAll('[data-chart="heatmap"] svg text[aria-label^="heatmap "]'))
        .map(t => ({label: t.getAttribute('aria-label'),
                    lines: Array.from(t.querySelectorAll('tspan')).map(s => s.textContent)}))
  };"""


def _close(shown: str, value: float, places: int) -> bool:
    """The text `shown` is `value` written with `places` decimals (within half a unit of the last one)."""
    try:
        return abs(float(shown) - value) <= 0.5 * 10 ** -places + 1e-12
    except ValueError:
        return False


def heatmap_problems(squares: List[Dict[str, Any]], bench: Dict[str, Any]) -> List[str]:
    """The heat map's squares (aria-label 'heatmap cell=C controller=K', three lines of text) against
    bench.json: every cell × controller once, its rate, Wilson interval and successes/episodes."""
    problems: List[str] = []
    expected = {(cell["name"], c): bench["controllers"][c]["cells"][cell["name"]]
                for c in bench["controllers"] for cell in bench["cells"]}
    seen = set()
    for square in squares:
        match = re.fullmatch(r"heatmap cell=(.*) controller=(.*)", square["label"])
        key = (match.group(1), match.group(2)) if match else None
        if key not in expected:
            problems.append(f"heat map: a square {square['label']!r} that bench.json does not have")
            continue
        if key in seen:
            problems.append(f"heat map: {key[0]} × {key[1]} appears twice")
        seen.add(key)
        want = expected[key]
        name = f"heat map {key[0]} × {key[1]}"
        lines = square["lines"]
        if len(lines) != 3:
            problems.append(f"{name}: {len(lines)} lines of text {lines}, expected rate, interval, k/n")
            continue
        if not _close(lines[0], want["success_rate"], 2):
            problems.append(f"{name}: shows success rate {lines[0]}, bench.json has {want['success_rate']}")
        interval = re.fullmatch(r"\[(.*), (.*)\]", lines[1])
        low, high = want["wilson95"]
        if not interval or not (_close(interval.group(1), low, 2) and _close(interval.group(2), high, 2)):
            problems.append(f"{name}: shows Wilson interval {lines[1]}, bench.json has [{low}, {high}]")
        if lines[2] != f"{want['successes']}/{want['episodes']}":
            problems.append(f"{name}: shows {lines[2]}, bench.json has {want['successes']}/{want['episodes']}")
    for key in expected:
        if key not in seen:
            problems.append(f"heat map: no square for {key[0]} × {key[1]}")
    return problems


def _network_failures(performance_log: List[Dict[str, Any]]) -> List[str]:
    urls: Dict[str, str] = {}
    failures: List[str] = []
    for entry in performance_log:
        message = json.loads(entry["message"])["message"]
        params = message.get("params", {})
        if message.get("method") == "Network.requestWillBeSent":
            urls[params.get("requestId", "")] = params.get("request", {}).get("url", "?")
        elif message.get("method") == "Network.loadingFailed":
            url = urls.get(params.get("requestId", ""), "?")
            failures.append(f"request failed: {url}: {params.get('errorText', '')}")
        elif message.get("method") == "Network.responseReceived":
            status = params.get("response", {}).get("status", 0)
            if status >= 400:
                failures.append(f"request failed: {params['response'].get('url')}: HTTP {status}")
    return failures


def check_page(page: str, bench_path: str, timeout_s: float = 60.0) -> Tuple[List[str], Dict[str, Any]]:
    """The problems of the page (empty: none) and what was read from it (charts, images, videos,
    heatmap), for the caller to assert on."""
    with open(bench_path, encoding="utf-8") as f:
        bench = json.load(f)
    driver = headless_browser.open_browser()
    try:
        driver.get("file://" + os.path.abspath(page))
        end = time.monotonic() + timeout_s
        while time.monotonic() < end and not driver.execute_script(PAGE_SETTLED):
            time.sleep(0.1)
        time.sleep(0.3)  # a last console message or network event after the page settled
        state = driver.execute_script(PAGE_STATE)
        console = driver.get_log("browser")
        network = driver.get_log("performance")
    finally:
        driver.quit()
    problems = [f"console error: {e['message']}" for e in console if e.get("level") == "SEVERE"]
    problems += _network_failures(network)
    if state["charts"] != "rendered":
        problems.append(f"charts not drawn: <body data-charts={state['charts']!r}> after {timeout_s:g} s")
    for image in state["images"]:
        if not image["complete"]:
            problems.append(f"image did not finish loading: {image['src']}")
        elif image["width"] == 0:
            problems.append(f"image missing or broken (naturalWidth 0): {image['src']}")
    for video in state["videos"]:
        if video["error"] or video["ready"] < 1:
            problems.append(f"video did not load: {video['src']} (readyState {video['ready']}, error {video['error']})")
    problems += heatmap_problems(state["heatmap"], bench)
    return problems, state


def main() -> int:
    if len(sys.argv) not in (2, 3):
        print(__doc__, file=sys.stderr)
        return 2
    page = sys.argv[1]
    bench = sys.argv[2] if len(sys.argv) == 3 else os.path.join(os.path.dirname(page), "bench.json")
    problems, state = check_page(page, bench)
    for p in problems:
        print(p)
    print(f"{page}: {len(state['images'])} images, {len(state['videos'])} videos, "
          f"{len(state['heatmap'])} heat-map squares checked; {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
