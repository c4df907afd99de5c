"""The report page in headless Chromium: it loads without a console error, a failed request or a broken
image, its heat map says bench.json's numbers; and the check itself catches a deleted image, a broken
image, an altered number and a script error in a copy of the page."""

import json
import re
import shutil

import pytest

import headless_browser
import page_check

NO_BROWSER = headless_browser.missing_browser()
pytestmark = [pytest.mark.browser,
              pytest.mark.skipif(NO_BROWSER is not None, reason=f"no headless browser: {NO_BROWSER}")]
CHARTS_PREFIX = "window.VSGRASP_CHARTS = "


def page_copy(bench_dir, tmp_path):
    """report.html and report_files/ copied into tmp_path (bench.json stays where it is)."""
    shutil.copy(bench_dir / "report.html", tmp_path / "report.html")
    shutil.copytree(bench_dir / "report_files", tmp_path / "report_files")
    return tmp_path


def check(folder, bench_dir):
    problems, state = page_check.check_page(str(folder / "report.html"), str(bench_dir / "bench.json"))
    print("\n".join(problems))
    return problems, state


def test_the_page_loads_cleanly_and_its_heat_map_is_bench_json(bench_dir):
    problems, state = check(bench_dir, bench_dir)
    assert problems == []
    assert state["charts"] == "rendered"
    assert len(state["heatmap"]) == 4  # 2 cells × 2 controllers, each matched against bench.json
    assert len(state["images"]) >= 4 and all(i["width"] > 0 for i in state["images"])
    # every run had --video: one player per example episode (a success and a failure where there is one)
    with open(bench_dir / "bench.json") as f:
        bench = json.load(f)
    examples = [e for c in bench["controllers"].values() for cell in c["cells"].values()
                for e in cell["examples"].values() if e is not None]
    assert len(state["videos"]) == len(examples) == 5
    with open(bench_dir / "report.html") as f:
        page = f.read()
    assert not re.search(r'(src|href)="(https?:)?//', page)  # nothing from the network


def test_the_check_reports_a_deleted_image(bench_dir, tmp_path):
    folder = page_copy(bench_dir, tmp_path)
    image = sorted((folder / "report_files" / "episodes").glob("*/*/episode_*/fig7.png"))[0]
    image.unlink()
    problems, _ = check(folder, bench_dir)
    url = image.relative_to(folder).as_posix()
    assert problems == [
        f"console error: file://{image} - Failed to load resource: net::ERR_FILE_NOT_FOUND",
        f"request failed: file://{image}: net::ERR_FILE_NOT_FOUND",
        f"image missing or broken (naturalWidth 0): {url}",
    ]


def test_the_check_reports_a_broken_image(bench_dir, tmp_path):
    folder = page_copy(bench_dir, tmp_path)
    image = sorted((folder / "report_files" / "episodes").glob("*/*/episode_*/plot.png"))[0]
    image.write_bytes(b"this is not a PNG")  # the file loads, the image does not decode
    problems, _ = check(folder, bench_dir)
    assert f"image missing or broken (naturalWidth 0): {image.relative_to(folder).as_posix()}" in problems


def test_the_check_reports_an_altered_number(bench_dir, tmp_path):
    folder = page_copy(bench_dir, tmp_path)
    charts_js = folder / "report_files" / "charts.js"
    text = charts_js.read_text()
    start = text.index(CHARTS_PREFIX) + len(CHARTS_PREFIX)
    charts = json.loads(text[start:text.rindex(";")])
    square = charts["heatmap"]["data"][0]["values"][0]
    was = square["rate"]
    square["rate"] = 0.5 if was != 0.5 else 0.25
    charts_js.write_text(text[:start] + json.dumps(charts) + ";\n")
    problems, _ = check(folder, bench_dir)
    assert problems == [f"heat map {square['cell']} × {square['controller']}: shows success rate "
                        f"{square['rate']:.2f}, bench.json has {was}"]


def test_the_check_reports_a_script_error(bench_dir, tmp_path):
    folder = page_copy(bench_dir, tmp_path)
    page = folder / "report.html"
    page.write_text(page.read_text().replace('data-chart="profiles"', 'data-chart="no-such-chart"'))
    problems, _ = check(folder, bench_dir)
    assert any(p.startswith("console error:") and "no chart spec named no-such-chart" in p for p in problems)
    assert "charts not drawn: <body data-charts='failed'> after 60 s" in problems
