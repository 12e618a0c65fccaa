"""Animations (GIF/MP4) and Rerun recordings of a robot's motion.

The motion here is synthetic (a triangle of contacts translating on a circle),
so the expected frame counts, entities and time ranges are known in advance.
"""

from __future__ import annotations

import importlib.util
import json
import math

import numpy as np
import pytest

from wmr_apps.animation import AnimationError, RobotMotion, animate

PIL = pytest.importorskip("PIL.Image")


def _motion(n: int = 12, with_all: bool = True) -> RobotMotion:
    t = np.linspace(0.0, 2.0, n)
    com = np.stack([np.cos(t), np.sin(t), np.full(n, 0.2)], axis=1)
    off = np.array([[0.3, 0.0, -0.2], [-0.15, 0.26, -0.2], [-0.15, -0.26, -0.2]])
    contacts = com[:, None, :] + off[None]
    extra = {}
    if with_all:
        extra = dict(
            centres=contacts + np.array([0.0, 0.0, 0.1]),
            forces=np.tile(np.array([10.0, 5.0, 160.0]), (n, 3, 1)),
            xi=np.linspace(60.0, 0.0, n),
            critical_axis=(np.arange(n) * 3 // n).astype(np.int64),
            normal_load=np.full((n, 3), 160.0),
            slip=np.zeros((n, 3)),
        )
    return RobotMotion(t=t, contacts=contacts, com=com, name="synthetic", **extra)


def _gif_frames(path) -> list[np.ndarray]:
    im = PIL.open(path)
    frames = []
    for k in range(im.n_frames):
        im.seek(k)
        frames.append(np.asarray(im.convert("RGB")))
    return frames


@pytest.mark.parametrize("n, max_frames, expected", [(5, 8, 5), (12, 8, 8), (12, 2, 2)])
def test_gif_frame_count(tmp_path, n, max_frames, expected):
    m = _motion(n)
    out = tmp_path / "robot.gif"
    written = animate(m, out, max_frames=max_frames,
                      height=lambda X, Y: 0.05 * np.sin(X) * np.cos(Y))
    frames = _gif_frames(out)
    assert written == expected
    assert len(frames) == expected
    # the robot moves: no two consecutive frames are the same picture
    assert all(np.any(a != b) for a, b in zip(frames, frames[1:], strict=False))


def test_frame_indices_keep_both_ends():
    m = _motion(101, with_all=False)
    idx = m.frame_indices(10)
    assert idx[0] == 0 and idx[-1] == 100 and len(idx) == 10
    assert np.all(np.diff(idx) > 0)


def test_critical_axis_drawn_red_when_margin_is_zero(tmp_path):
    """The last frame has xi = 0: the critical axis is drawn in the red end of the scale."""
    m = _motion(4)
    out = tmp_path / "robot.gif"
    animate(m, out)
    last = _gif_frames(out)[-1].astype(int)
    r, g, b = last[..., 0], last[..., 1], last[..., 2]
    reddish = (r > 150) & (g < 80) & (b < 80)
    assert reddish.sum() > 20  # a thick line of the RdYlGn colour for 0


def test_mp4_frame_count(tmp_path):
    imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")
    m = _motion(10)
    out = tmp_path / "robot.mp4"
    assert animate(m, out, fps=10) == 10
    n_frames, _secs = imageio_ffmpeg.count_frames_and_secs(str(out))
    assert n_frames == 10


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"contacts": np.zeros((3, 2, 3))}, "contacts must have shape (3, n >= 3, 3)"),
        ({"com": np.zeros((3, 2))}, "com must have shape (3, 3)"),
        ({"xi": np.zeros(2)}, "xi must have shape (3,)"),
        ({"t": np.array([0.0, 2.0, 1.0])}, "t must be finite and non-decreasing"),
    ],
)
def test_bad_motion_is_refused(kwargs, message):
    base = dict(t=np.arange(3.0), contacts=np.zeros((3, 3, 3)), com=np.zeros((3, 3)))
    base.update(kwargs)
    with pytest.raises(AnimationError) as e:
        RobotMotion(**base)
    assert message in str(e.value)


def test_unknown_format_is_refused(tmp_path):
    with pytest.raises(AnimationError, match=r"unknown animation format '\.avi'"):
        animate(_motion(3), tmp_path / "robot.avi")
    assert not (tmp_path / "robot.avi").exists()


def test_rerun_recording_entities_and_time_range(tmp_path):
    pytest.importorskip("rerun")
    from wmr_apps.rerun_log import read_entities, write_recording

    m = _motion(12)
    out = tmp_path / "run.rrd"
    rot = np.tile(np.eye(3), (12, 1, 1))
    write_recording(m, out, height=lambda X, Y: 0.0 * X, rotation=rot)
    ent = read_entities(out)
    for name in ("/world/contacts", "/world/support_polygon", "/world/critical_axis",
                 "/world/forces", "/world/robot", "/series/xi",
                 "/series/normal_load/wheel_1", "/world/robot_wheels/wheel_3"):
        rows, t0, t1 = ent[name]
        assert rows == 12, name
        assert math.isclose(t0, 0.0, abs_tol=1e-9) and math.isclose(t1, 2.0, abs_tol=1e-9), name
    assert ent["/world/terrain"][0] == 1  # static mesh
    with pytest.raises(AnimationError, match="must end in .rrd"):
        write_recording(m, tmp_path / "run.txt")


# ----------------------------------------------------------------------------- through wmr-cases


def test_wmr_cases_animates_a_wmr3_run(tmp_path, capsys):
    """n_out samples of a wmr3 run -> n_out frames; the recording spans the run's time."""
    from wmr_apps.cases.cli import main

    rc = main(["run", "wmr3-stability-plane", "--out", str(tmp_path), "--set", "t_end=0.2",
               "--set", "n_out=6", "--animate", "--rerun", "run.rrd"])
    assert rc == 0, capsys.readouterr().err
    assert len(_gif_frames(tmp_path / "animation.gif")) == 6
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["animation_frames"] == 6 and "_motion" not in summary
    if importlib.util.find_spec("rerun") is not None:
        from wmr_apps.rerun_log import read_entities

        ent = read_entities(tmp_path / "run.rrd")
        assert ent["/world/contacts"][0] == 6
        assert math.isclose(ent["/series/xi"][2], 0.2, rel_tol=1e-9)
        assert "/world/terrain" not in ent  # the level Plane is not a graph: no height map


def test_wmr_cases_animates_the_direct_kinematics(tmp_path, capsys):
    from wmr_apps.cases.cli import main

    rc = main(["run", "wmr3-direct-kinematics", "--out", str(tmp_path), "--set", "t_end=0.5",
               "--set", "n_out=7", "--animate"])
    assert rc == 0, capsys.readouterr().err
    assert len(_gif_frames(tmp_path / "animation.gif")) == 7


def test_wmr_cases_animates_an_omni_run(tmp_path, capsys):
    """The omni line: one frame per output sample (fewer than max_frames here)."""
    from wmr_apps.cases.cli import main

    rc = main(["run", "omni-line-pid", "--out", str(tmp_path), "--set", "t_end=0.3",
               "--animate", "line.gif"])
    assert rc == 0, capsys.readouterr().err
    summary = json.loads((tmp_path / "summary.json").read_text())
    frames = _gif_frames(tmp_path / "line.gif")
    assert len(frames) == summary["animation_frames"] >= 2


@pytest.mark.parametrize("args, message", [
    (["--animate", "a.png"], "--animate a.png: the file must end in .gif or .mp4"),
    (["--rerun", "a.gif"], "--rerun a.gif: the file must end in .rrd"),
])
def test_wmr_cases_view_options_checked_before_the_run(tmp_path, capsys, args, message):
    from wmr_apps.cases.cli import main

    assert main(["run", "omni-line-pid", "--out", str(tmp_path / "o"), *args]) == 2
    assert message in capsys.readouterr().err
    assert not (tmp_path / "o").exists()
