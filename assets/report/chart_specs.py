"""The report's Vega specs (Vega 5, drawn as SVG in the page by render.js): the success heat map with its
Wilson intervals, the scores with their ci95, the performance profiles, the paired differences and the
outcome counts. Each function takes the checked bench folder (bench_folder.BenchFolder) and returns
one spec as a dict; the data are inline, so the page reads no file but report_files/charts.js."""

from __future__ import annotations

from typing import Any, Dict, List

from bench_folder import BenchFolder

FONT = "DejaVu Sans, Helvetica, Arial, sans-serif"
CONFIG = {
    "background": "white",
    "text": {"font": FONT},
    "axis": {"labelFont": FONT, "titleFont": FONT, "labelFontSize": 12, "titleFontSize": 13,
             "titleFontWeight": "normal", "gridColor": "#e3e3e3"},
    "legend": {"labelFont": FONT, "titleFont": FONT, "labelFontSize": 12, "titleFontSize": 12,
               "titleFontWeight": "normal"},
    "title": {"font": FONT, "fontSize": 14},
}
# an outcome keeps its colour across cells; success is green, the rest a categorical scheme
OUTCOME_COLOURS = {"success": "#2e9e44", "timeout": "#9e9e9e", "missed": "#f0a030", "target_lost": "#7f5fbf",
                   "collision": "#d7301f", "dropped": "#e377c2", "slipped": "#8c564b", "unreachable": "#17becf",
                   "physics_diverged": "#000000", "render_failed": "#bcbd22"}
EXTRA_COLOURS = ["#1f77b4", "#ff7f0e", "#aec7e8", "#98df8a", "#c5b0d5", "#c49c94", "#f7b6d2", "#dbdb8d"]


def _spec(**parts: Any) -> Dict[str, Any]:
    spec: Dict[str, Any] = {"$schema": "https://vega.github.io/schema/vega/v5.json", "padding": 8,
                            "config": CONFIG}
    spec.update(parts)
    return spec


def heatmap(b: BenchFolder) -> Dict[str, Any]:
    """Success rate per cell (rows) × controller (columns); each square says the rate, the Wilson
    interval and k/n as text (its aria-label names the cell and the controller)."""
    rows = []
    for controller in b.controllers:
        for cell in b.cells:
            c = b.bench["controllers"][controller]["cells"][cell]
            rows.append({"cell": cell, "controller": controller, "rate": c["success_rate"],
                         "low": c["wilson95"][0], "high": c["wilson95"][1], "successes": c["successes"],
                         "episodes": c["episodes"]})
    width = max(190 * len(b.controllers), 240)
    height = 84 * len(b.cells)
    return _spec(
        width=width, height=height,
        data=[{"name": "cells", "values": rows}],
        scales=[
            {"name": "x", "type": "band", "domain": b.controllers, "range": "width", "padding": 0.04},
            {"name": "y", "type": "band", "domain": b.cells, "range": "height", "padding": 0.06},
            {"name": "colour", "type": "linear", "domain": [0, 1], "range": {"scheme": "blues"},
             "zero": True},
        ],
        axes=[
            {"orient": "top", "scale": "x", "domain": False, "ticks": False, "labelFontSize": 14,
             "labelFontWeight": "bold", "labelPadding": 6},
            {"orient": "left", "scale": "y", "domain": False, "ticks": False, "labelFontSize": 14,
             "labelPadding": 8, "labelLimit": 220},
        ],
        legends=[{"fill": "colour", "type": "gradient", "title": "success rate", "direction": "vertical",
                  "gradientLength": max(height - 30, 60), "format": ".1f",
                  "values": [0, 0.2, 0.4, 0.6, 0.8, 1]}],
        marks=[
            {"type": "rect", "from": {"data": "cells"}, "encode": {"enter": {
                "x": {"scale": "x", "field": "controller"}, "width": {"scale": "x", "band": 1},
                "y": {"scale": "y", "field": "cell"}, "height": {"scale": "y", "band": 1},
                "fill": {"scale": "colour", "field": "rate"}, "cornerRadius": {"value": 3},
                "tooltip": {"signal": "datum.cell + ' × ' + datum.controller"}}}},
            {"type": "text", "name": "heatmap-numbers", "from": {"data": "cells"}, "encode": {"enter": {
                "x": {"scale": "x", "field": "controller", "band": 0.5},
                "y": {"scale": "y", "field": "cell", "band": 0.5, "offset": -18},
                "align": {"value": "center"}, "baseline": {"value": "middle"}, "fontSize": {"value": 14},
                "lineHeight": {"value": 18},
                "text": {"signal": "[format(datum.rate, '.2f'), '[' + format(datum.low, '.2f') + ', '"
                                   " + format(datum.high, '.2f') + ']', datum.successes + '/' + datum.episodes]"},
                "fontWeight": {"value": "bold"},
                "fill": {"signal": "datum.rate > 0.55 ? 'white' : '#1a1a1a'"},
                "description": {"signal": "'heatmap cell=' + datum.cell + ' controller=' + datum.controller"}}}},
        ],
    )


def _interval_chart(rows: List[Dict[str, Any]], domain: List[float], x_title: str, zero_line: bool,
                    width: int = 520) -> Dict[str, Any]:
    """Points with their ci95 as horizontal rules, one row per `label` and one colour per `series`."""
    labels = list(dict.fromkeys(r["label"] for r in rows))
    series = list(dict.fromkeys(r["series"] for r in rows))
    height = 30 * len(labels) * max(1, len(series))
    marks: List[Dict[str, Any]] = []
    if zero_line:
        marks.append({"type": "rule", "encode": {"enter": {
            "x": {"scale": "x", "value": 0}, "y": {"value": 0}, "y2": {"signal": "height"},
            "stroke": {"value": "#888"}, "strokeDash": {"value": [4, 3]}}}})
    marks.append({"type": "group", "from": {"facet": {"name": "row", "data": "points", "groupby": "label"}},
                  "encode": {"enter": {"y": {"scale": "y", "field": "label"}, "height": {"scale": "y", "band": 1}}},
                  "signals": [{"name": "height", "update": "bandwidth('y')"}],
                  "scales": [{"name": "inner", "type": "band", "domain": series, "range": "height",
                              "padding": 0.2}],
                  "marks": [
                      {"type": "rule", "from": {"data": "row"}, "encode": {"enter": {
                          "x": {"scale": "x", "field": "low"}, "x2": {"scale": "x", "field": "high"},
                          "y": {"scale": "inner", "field": "series", "band": 0.5},
                          "stroke": {"scale": "colour", "field": "series"}, "strokeWidth": {"value": 2.5}}}},
                      {"type": "symbol", "from": {"data": "row"}, "encode": {"enter": {
                          "x": {"scale": "x", "field": "mean"},
                          "y": {"scale": "inner", "field": "series", "band": 0.5},
                          "fill": {"scale": "colour", "field": "series"}, "size": {"value": 70},
                          "tooltip": {"signal": "datum.label + ' ' + datum.series + ': ' + format(datum.mean, '.3f')"
                                                " + ' [' + format(datum.low, '.3f') + ', '"
                                                " + format(datum.high, '.3f') + ']'"}}}},
                  ]})
    return _spec(
        width=width, height=height,
        data=[{"name": "points", "values": rows}],
        scales=[
            {"name": "x", "type": "linear", "domain": domain, "range": "width", "nice": False, "zero": False},
            {"name": "y", "type": "band", "domain": labels, "range": "height", "padding": 0.1},
            {"name": "colour", "type": "ordinal", "domain": series, "range": "category"},
        ],
        axes=[{"orient": "bottom", "scale": "x", "grid": True, "title": x_title, "tickCount": 10},
              {"orient": "left", "scale": "y", "domain": False, "ticks": False, "labelFontSize": 13,
               "labelLimit": 240}],
        legends=[{"fill": "colour", "orient": "right"}] if len(series) > 1 else [],
        marks=marks,
    )


def scores(b: BenchFolder) -> Dict[str, Any]:
    """Score (mean success over cells) and IQM per controller, each with its ci95."""
    rows = []
    for controller in b.controllers:
        entry = b.bench["controllers"][controller]
        for key, name in (("score", "score"), ("iqm", "IQM")):
            rows.append({"label": controller, "series": name, "mean": entry[key]["mean"],
                         "low": entry[key]["ci95"][0], "high": entry[key]["ci95"][1]})
    return _interval_chart(rows, [0, 1], "success (mean over cells), with ci95", zero_line=False, width=420)


def pair_differences(b: BenchFolder) -> Dict[str, Any]:
    """The overall difference a − b of each pair with its ci95 (right of the dashed line: a is better)."""
    rows = [{"label": f"{p['a']} − {p['b']}", "series": "difference", "mean": p["difference"]["mean"],
             "low": p["difference"]["ci95"][0], "high": p["difference"]["ci95"][1]} for p in b.bench["pairs"]]
    return _interval_chart(rows, [-1, 1], "difference in success (a − b), with ci95", zero_line=True)


def profiles(b: BenchFolder) -> Dict[str, Any]:
    """Performance profiles: the fraction of cells whose success rate is at least τ, per controller."""
    rows = [{"controller": c, "tau": p["tau"], "fraction": p["fraction"]}
            for c in b.controllers for p in b.bench["controllers"][c]["profile"]]
    return _spec(
        width=520, height=300,
        data=[{"name": "profile", "values": rows}],
        scales=[
            {"name": "x", "type": "linear", "domain": [0, 1], "range": "width"},
            {"name": "y", "type": "linear", "domain": [0, 1], "range": "height"},
            {"name": "colour", "type": "ordinal", "domain": b.controllers, "range": "category"},
        ],
        axes=[{"orient": "bottom", "scale": "x", "grid": True, "title": "τ (success rate threshold)"},
              {"orient": "left", "scale": "y", "grid": True, "title": "fraction of cells with success ≥ τ"}],
        legends=[{"stroke": "colour", "fill": "colour", "orient": "right", "title": "controller",
                  "symbolType": "stroke"}],
        marks=[{"type": "group", "from": {"facet": {"name": "series", "data": "profile", "groupby": "controller"}},
                "marks": [
                    {"type": "line", "from": {"data": "series"}, "sort": {"field": "datum.tau"}, "encode": {"enter": {
                        "x": {"scale": "x", "field": "tau"}, "y": {"scale": "y", "field": "fraction"},
                        "stroke": {"scale": "colour", "field": "controller"}, "strokeWidth": {"value": 2.5},
                        "interpolate": {"value": "step-before"}, "strokeOpacity": {"value": 0.85}}}},
                    {"type": "symbol", "from": {"data": "series"}, "encode": {"enter": {
                        "x": {"scale": "x", "field": "tau"}, "y": {"scale": "y", "field": "fraction"},
                        "fill": {"scale": "colour", "field": "controller"}, "size": {"value": 24},
                        "tooltip": {"signal": "datum.controller + ': τ = ' + format(datum.tau, '.2f') + ', '"
                                              " + format(datum.fraction, '.2f')"}}}}]}],
    )


def outcomes(b: BenchFolder) -> Dict[str, Any]:
    """Failure modes: the outcome counts of each cell × controller as a stacked bar (success first)."""
    names: List[str] = ["success"]
    for c in b.controllers:
        for cell in b.cells:
            for outcome in sorted(b.bench["controllers"][c]["cells"][cell]["outcomes"]):
                if outcome not in names:
                    names.append(outcome)
    extra = iter(EXTRA_COLOURS * 4)
    colours = [OUTCOME_COLOURS.get(n) or next(extra) for n in names]
    rows, labels = [], []
    for cell in b.cells:
        for c in b.controllers:
            label = f"{cell} · {c}"
            labels.append(label)
            counts = b.bench["controllers"][c]["cells"][cell]["outcomes"]
            for order, outcome in enumerate(names):
                if counts.get(outcome):
                    rows.append({"row": label, "outcome": outcome, "order": order, "count": counts[outcome],
                                 "share": counts[outcome] / max(1, sum(counts.values()))})
    return _spec(
        width=520, height=26 * len(labels),
        data=[{"name": "counts", "values": rows,
               "transform": [{"type": "stack", "groupby": ["row"], "field": "share",
                              "sort": {"field": "order"}}]}],
        scales=[
            {"name": "x", "type": "linear", "domain": [0, 1], "range": "width"},
            {"name": "y", "type": "band", "domain": labels, "range": "height", "padding": 0.2},
            {"name": "colour", "type": "ordinal", "domain": names, "range": colours},
        ],
        axes=[{"orient": "bottom", "scale": "x", "format": "%", "title": "share of the cell's episodes",
               "grid": True},
              {"orient": "left", "scale": "y", "domain": False, "ticks": False, "labelLimit": 240}],
        legends=[{"fill": "colour", "orient": "right", "title": "outcome"}],
        marks=[
            {"type": "rect", "from": {"data": "counts"}, "encode": {"enter": {
                "x": {"scale": "x", "field": "y0"}, "x2": {"scale": "x", "field": "y1"},
                "y": {"scale": "y", "field": "row"}, "height": {"scale": "y", "band": 1},
                "fill": {"scale": "colour", "field": "outcome"}, "stroke": {"value": "white"},
                "tooltip": {"signal": "datum.row + ': ' + datum.outcome + ' ' + datum.count"}}}},
            {"type": "text", "from": {"data": "counts"}, "encode": {"enter": {
                "x": {"scale": "x", "signal": "(datum.y0 + datum.y1) / 2"},
                "y": {"scale": "y", "field": "row", "band": 0.5}, "align": {"value": "center"},
                "baseline": {"value": "middle"}, "fill": {"value": "white"}, "fontSize": {"value": 11},
                "text": {"signal": "datum.share >= 0.08 ? datum.outcome + ' ' + datum.count : ''"}}}},
        ],
    )


def all_specs(b: BenchFolder) -> Dict[str, Dict[str, Any]]:
    """Every chart of the page by the name its <div data-chart> gives."""
    return {"heatmap": heatmap(b), "scores": scores(b), "profiles": profiles(b),
            "pairs": pair_differences(b), "outcomes": outcomes(b)}
