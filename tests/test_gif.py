"""The GIF recorder (issue 13, item 9): real-time playback, and the frame count of the file written."""

from __future__ import annotations

from pathlib import Path

import pytest

from htask.recipes.scene import resolve_scene

pytestmark = pytest.mark.slow


def test_gif_plays_at_real_time_and_reports_the_files_frames(tmp_path: Path) -> None:
    from PIL import Image

    from htask.robot.gif import EVERY_STEPS, GifRecorder
    from htask.robot.world import World

    with World(resolve_scene("table-1")) as world:
        recorder = GifRecorder(world)
        recorder.attach()
        q = world.arm_command("left")
        for k in range(10 * EVERY_STEPS):
            q[0] -= 0.0005  # the left shoulder turns slowly: every frame differs
            world.set_arm_targets("left", q.tolist())
            world.step(1)
        recorder.detach()
        simulated = world.sim_time_s
        frames, playing = recorder.save_with_time(tmp_path / "run.gif")
    interval = EVERY_STEPS * world.time_step
    assert (interval * 100) == pytest.approx(round(interval * 100)), "a whole number of centiseconds"
    with Image.open(tmp_path / "run.gif") as gif:
        assert gif.n_frames == frames == 11
        durations = []
        for i in range(gif.n_frames):
            gif.seek(i)
            durations.append(gif.info["duration"])
    assert set(durations) == {round(interval * 1000)}
    assert abs(playing - simulated) <= interval + 1e-9  # one frame shows t = 0, one the end
