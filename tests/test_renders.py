"""Renders made from the log: run.png by stage, run.mp4 (H.264, yuv420p), telemetry.csv."""

from __future__ import annotations

import csv
import json
import subprocess

import cv2
import imageio_ffmpeg
import pytest

from linefollow_sim.cli import main
from tests.conftest import MAZES


@pytest.fixture(scope="module")
def fig2_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("fig2")
    code = main(
        [
            "run",
            str(MAZES / "paper_fig2.toml"),
            "--out",
            str(out),
            "--seed",
            "2",
            "--video",
            "--video-speed",
            "8",
            "--telemetry",
            "--telemetry-every",
            "5",
        ]
    )
    assert code == 0
    return out


def test_video_is_h264_yuv420p_at_the_asked_speed(fig2_run):
    probe = subprocess.run(
        [imageio_ffmpeg.get_ffmpeg_exe(), "-i", str(fig2_run / "run.mp4")],
        capture_output=True,
        text=True,
        check=False,
    ).stderr
    assert "h264" in probe and "yuv420p" in probe
    report = json.loads((fig2_run / "report.json").read_text())
    cap = cv2.VideoCapture(str(fig2_run / "run.mp4"))
    frames = int(cap.get(cv2.CAP_PROP_FRAME_COUNT))
    fps = cap.get(cv2.CAP_PROP_FPS)
    ok, frame = cap.read()
    assert ok and frame.shape[0] > 100
    # 8 simulated seconds per video second.
    assert frames / fps == pytest.approx(report["sim_time_s"] / 8, abs=0.2)


def test_telemetry_has_truth_and_estimate_every_fifth_tick(fig2_run):
    with open(fig2_run / "telemetry.csv") as f:
        rows = list(csv.DictReader(f))
    assert {"true_x_m", "est_x_m", "ir7", "left_counts", "phase", "stage"} <= set(rows[0])
    dt = float(rows[2]["t_s"]) - float(rows[1]["t_s"])
    assert dt == pytest.approx(0.010)  # 5 ticks of 2 ms
    assert {r["stage"] for r in rows} == {"explore", "fast"}
    # The estimate is in the maze's frame: it follows the truth, to a few centimetres over
    # the first metre (it drifts later: the firmware knows only the nominal wheels).
    first = [r for r in rows if float(r["t_s"]) < 3.0]
    worst = max(
        abs(float(r["true_x_m"]) - float(r["est_x_m"]))
        + abs(float(r["true_y_m"]) - float(r["est_y_m"]))
        for r in first
    )
    assert worst < 0.05


def test_png_is_drawn_by_stage_with_the_map(fig2_run):
    img = cv2.imread(str(fig2_run / "run.png"))
    assert img is not None and img.shape[0] > 500
    # Exploration blue and fast-run red both appear on the picture.
    b, g, r = img[..., 0].astype(int), img[..., 1].astype(int), img[..., 2].astype(int)
    assert ((b > 150) & (r < 120) & (g < 170)).sum() > 200
    assert ((r > 150) & (b < 120) & (g < 120)).sum() > 200
