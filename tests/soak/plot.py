#!/usr/bin/python3
"""Draws the soak's figures (tests/soak/soak.sh) into OUT/soak.png and prints the verdict.

Reads OUT/{node,monitor,window}.jsonl, the once-a-minute lines of `--stats`
(resources/schemas/run-stats.schema.json). Targets (issue 18): after the first 5 minutes,
resident memory grows by at most 5 %; the per-frame time stays flat (here: the mean of the last
10 minutes within 10 % of minutes 5 to 15), judged both on the wall-clock stage times and on the
process's CPU time per frame, which does not grow when the soak's other processes compete for
the cores; the window's history stays within 20 000 snapshots and 768 MB of images. Needs
Debian's python3-matplotlib.
"""
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PROCESSES = {"node": "anchorlab ros", "monitor": "monitor window", "window": "window alone"}


def read(path):
    lines = []
    for text in path.read_text().splitlines():
        if text.strip():
            lines.append(json.loads(text))
    return lines


def per_frame_ms(line):
    return sum(stage["mean"] for stage in line["stage_ms"].values())


def cpu_per_frame_ms(line):
    return line.get("cpu_ms_per_frame", float("nan"))


def mean(values):
    return sum(values) / len(values) if values else float("nan")


def verdict(name, lines):
    minutes = [line["wall_s"] / 60 for line in lines]
    after5 = [line for line, m in zip(lines, minutes) if m >= 5]
    out = []
    if len(after5) >= 2:
        first, last = after5[0]["rss_mb"], after5[-1]["rss_mb"]
        growth = 100 * (last - first) / first
        out.append(f"memory {first:.0f} MB at {after5[0]['wall_s'] / 60:.0f} min → {last:.0f} MB "
                   f"at {after5[-1]['wall_s'] / 60:.0f} min: {growth:+.1f} % "
                   f"({'within' if growth <= 5 else 'OVER'} the 5 % target)")
    late_from = minutes[-1] - 10 if minutes else 0
    for what, figure in (("per-frame time", per_frame_ms), ("CPU per frame", cpu_per_frame_ms)):
        early = [figure(line) for line, m in zip(lines, minutes) if 5 <= m < 15 and line["frames"]]
        late = [figure(line) for line, m in zip(lines, minutes) if m >= late_from and line["frames"]]
        if early and late and mean(early) > 0:
            drift = 100 * (mean(late) - mean(early)) / mean(early)
            out.append(f"{what} {mean(early):.1f} ms (min 5–15) → {mean(late):.1f} ms (last 10 min): "
                       f"{drift:+.1f} % ({'flat' if abs(drift) <= 10 else 'NOT flat'} by ±10 %)")
    frames = sum(line["frames"] for line in lines)
    skipped = sum(line["skipped"] for line in lines)
    out.append(f"{frames} frames processed, {skipped} skipped by the source, "
               f"stream time {lines[-1]['stream_s']:.0f} s in {lines[-1]['wall_s']:.0f} s")
    extra = lines[-1].get("extra", {})
    if "history_snapshots" in extra:
        most = max(line["extra"]["history_snapshots"] for line in lines)
        most_mb = max(line["extra"].get("history_mb", line["extra"]["history_view_mb"])
                      for line in lines)
        ok = most <= 20000 and most_mb <= 768
        out.append(f"history at most {most:.0f} snapshots, {most_mb:.0f} MB "
                   f"({'within' if ok else 'OVER'} the 20 000 / 768 MB bound)")
    if "anchors" in extra:
        out.append(f"anchors {lines[0]['extra']['anchors']:.0f} → {extra['anchors']:.0f}; "
                   f"{extra.get('refused_requests', 0):.0f} requests refused")
    return [f"{PROCESSES[name]}: {text}" for text in out]


def main():
    out = Path(sys.argv[1])
    runs = {name: read(out / f"{name}.jsonl") for name in PROCESSES if (out / f"{name}.jsonl").exists()}
    runs = {name: lines for name, lines in runs.items() if lines}
    if not runs:
        sys.exit(f"plot.py: no figures in {out}")
    figure, (memory, timing, cpu, rate) = plt.subplots(4, 1, figsize=(9, 12), sharex=True)
    for name, lines in runs.items():
        minutes = [line["wall_s"] / 60 for line in lines]
        memory.plot(minutes, [line["rss_mb"] for line in lines], marker=".", label=PROCESSES[name])
        timing.plot(minutes, [per_frame_ms(line) for line in lines], marker=".", label=PROCESSES[name])
        cpu.plot(minutes, [cpu_per_frame_ms(line) for line in lines], marker=".", label=PROCESSES[name])
        rate.plot(minutes, [line["frames"] / max(line["interval_s"], 1e-9) for line in lines],
                  marker=".", label=f"{PROCESSES[name]}: frames/s")
        rate.plot(minutes, [line["skipped"] / max(line["interval_s"], 1e-9) for line in lines],
                  linestyle="--", label=f"{PROCESSES[name]}: skipped/s")
    memory.set_ylabel("resident memory, MB")
    timing.set_ylabel("per frame, wall ms\n(sum of stage means)")
    cpu.set_ylabel("CPU per frame, ms\n(the whole process)")
    rate.set_ylabel("frames a second")
    rate.set_xlabel("minutes")
    for axes in (memory, timing, cpu, rate):
        axes.axvline(5, color="grey", linewidth=0.5)
        axes.grid(alpha=0.3)
        axes.legend(fontsize="small")
    memory.set_title("anchorlab soak: generated shell games, fresh seeds")
    figure.tight_layout()
    figure.savefig(out / "soak.png", dpi=80)
    for name, lines in runs.items():
        for line in verdict(name, lines):
            print(line)
    print(f"plot: {out / 'soak.png'}")


if __name__ == "__main__":
    main()
