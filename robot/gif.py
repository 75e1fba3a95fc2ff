"""Record a simulation into an animated GIF from a fixed camera, in DIRECT mode.

Rendering is the most expensive thing PyBullet does here (TinyRenderer is a
software rasteriser: 40 ms a frame at 320x240, 20 ms at 200x150 on one core),
so frames are taken only every :data:`EVERY_STEPS` physics steps at a small
size, and only when ``--record`` asks for them.  The recorder wraps the
world's ``step`` for the duration of the run, so the motion code does not know
it is being filmed.

**Real time.**  GIF frame durations are whole centiseconds, so the frame
interval is chosen to be one exactly: 60 steps at 240 Hz is 250 ms (4 frames
per simulated second).  The 8-step interval used before (33.3 ms) was stored
as 30 ms and played 10 % fast.  :meth:`GifRecorder.save` returns the frame
count of the written file (read back: the writer merges identical
consecutive frames) and its playing time, which equals the simulated time.

**Cost.**  Recording adds about 3.5 s of rendering per 35 s tea run: within 3
times the unrecorded wall time (``python -m bench.sim`` measures it).  It used
to be 11.5 times at 320x240 and 30 frames per second.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from htask.core import progress

if TYPE_CHECKING:
    from htask.robot.world import World

EVERY_STEPS = 60
"""Steps between frames: 60 / 240 Hz = 250 ms, a whole number of centiseconds (real-time playback)."""
WIDTH, HEIGHT = 200, 150
MAX_FRAMES = 3000
"""At most 12.5 simulated minutes of frames; later steps are not filmed (the playing time then says so)."""
CAMERA_TARGET = (0.45, 0.0, 0.95)
CAMERA_DISTANCE = 2.3
CAMERA_YAW = 120.0
CAMERA_PITCH = -30.0


class GifRecorder:
    """Collects frames while attached; :meth:`save` writes them as one GIF (Pillow)."""

    def __init__(self, world: "World", every: int = EVERY_STEPS, size: tuple[int, int] = (WIDTH, HEIGHT)) -> None:
        self.world = world
        self.every = every
        self.size = size
        self.frames: list = []
        self._original = None
        c = world.client
        self._view = c.computeViewMatrixFromYawPitchRoll(CAMERA_TARGET, CAMERA_DISTANCE, CAMERA_YAW, CAMERA_PITCH,
                                                         0.0, 2)
        self._projection = c.computeProjectionMatrixFOV(50.0, size[0] / size[1], 0.05, 10.0)

    def capture(self) -> None:
        from PIL import Image

        if len(self.frames) >= MAX_FRAMES:
            return
        w, h = self.size
        c = self.world.client
        _, _, rgba, _, _ = c.getCameraImage(w, h, self._view, self._projection, renderer=self.world.p.ER_TINY_RENDERER)
        image = Image.frombuffer("RGBA", (w, h), bytes(bytearray(rgba)) if not hasattr(rgba, "tobytes")
                                 else rgba.tobytes(), "raw", "RGBA", 0, 1)
        self.frames.append(image.convert("RGB").quantize(colors=128))

    def attach(self) -> None:
        """Wrap ``world.step`` so that every ``every``-th physics step also takes a frame."""
        world = self.world
        original = world.step
        self._original = original

        def step(n: int = 1) -> None:
            for _ in range(int(n)):
                original(1)
                if world.steps % self.every == 0:
                    self.capture()

        world.step = step  # type: ignore[method-assign]
        self.capture()

    def detach(self) -> None:
        if self._original is not None:
            del self.world.step  # back to the class method
            self._original = None

    def save(self, path: Path | str) -> int:
        """Write the GIF (frame duration = simulated time between frames); returns the file's frame count."""
        return self.save_with_time(path)[0]

    def save_with_time(self, path: Path | str) -> tuple[int, float]:
        """Write the GIF; (frames in the written file, its playing time in s), both read back from it."""
        if not self.frames:
            return 0, 0.0
        from PIL import Image

        duration_ms = int(round(1000 * self.every * self.world.time_step))
        first, rest = self.frames[0], self.frames[1:]
        with progress.stage(f"GIF of {len(self.frames)} frames"):  # seconds for a long run
            first.save(str(path), save_all=True, append_images=rest, duration=duration_ms, loop=0, optimize=False)
        with Image.open(str(path)) as written:
            frames, total_ms = 0, 0
            for index in range(getattr(written, "n_frames", 1)):
                written.seek(index)
                frames += 1
                total_ms += int(written.info.get("duration", duration_ms))
        return frames, total_ms / 1000.0
