#!/usr/bin/env python3
"""One markdown row per `vsgrasp run` folder: grasped, other outcomes, median time to grasp, median
tracking error (eq. 14), mean eq. (14) over all servoing frames (hand-over transients included), median share of servoing frames driven by the net, control cost per camera frame
(controller incl. the learner), real-time factor."""
import json
import os
import sys


def fmt(v, unit=""):
    return "—" if v is None else f"{v:.2f}{unit}"


def per_frame_ms(timing):
    parts = timing.get("episodes_total", {})
    frames = parts.get("camera_frames", 0)
    return f"{1000 * parts.get('control_s', 0) / frames:.3f} ms" if frames else "—"


print("| run | grasped | other outcomes | median time to grasp | median tracking error | mean e, servo frames | net share | control per frame | RTF |")
print("|---|---|---|---|---|---|---|---|---|")
for d in sys.argv[1:]:
    if not os.path.isdir(d):
        continue
    try:
        s = json.load(open(os.path.join(d, "summary.json")))
        t = json.load(open(os.path.join(d, "timing.json")))
    except (OSError, ValueError) as e:
        print(f"| {os.path.basename(d)} | (no summary: {e}) | | | | | | | |")
        continue
    other = ", ".join(f"{n} {k}" for k, n in sorted(s["outcomes"].items()) if k != "success") or "—"
    print(f"| {os.path.basename(d)} | {s['successes']}/{s['episodes']} | {other} | "
          f"{fmt(s.get('median_time_to_grasp_s'), ' s')} | {fmt(s.get('median_tracking_err_px'), ' px')} | "
          f"{fmt(s.get('mean_servo_err_px'), ' px')} | {fmt(s.get('median_net_share'))} | {per_frame_ms(t)} | {t.get('real_time_factor', 0):.1f} |")
