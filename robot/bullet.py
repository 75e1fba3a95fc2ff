"""A PyBullet connection whose functions are bound to its client id once, not on every call.

Why not ``pybullet_utils.bullet_client.BulletClient``: it builds a fresh
``functools.partial`` (after an ``inspect.isbuiltin`` test) inside
``__getattr__`` on *every* attribute access.  A pick-and-place run makes a few
hundred thousand PyBullet calls (control targets, joint states, contact and
ray queries every 240 Hz step), and that wrapper alone cost about a tenth of
a run's CPU time.  :class:`BoundClient` makes the partials once at connect
time and stores them as instance attributes, so ``client.stepSimulation()``
is one attribute read plus the C call.  Everything else (constants such as
``client.WORLD_FRAME``, per-connection isolation, disconnect on garbage
collection in the creating process) behaves as with ``BulletClient``.
"""

from __future__ import annotations

import functools
import inspect
import os


def import_pybullet():  # noqa: ANN201 - the pybullet module
    """``import pybullet`` without its "pybullet build time: ..." line, which its C code writes on stderr.

    The banner says nothing a user needs, on every run; file descriptor 2 is
    pointed at nowhere for the import alone (the first one; later ones are free).
    """
    import sys

    if "pybullet" in sys.modules:
        return sys.modules["pybullet"]
    sys.stderr.flush()
    try:
        saved = os.dup(2)
    except OSError:  # no real fd 2 (embedded use)
        import pybullet

        return pybullet
    null = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(null, 2)
        import pybullet
    finally:
        os.dup2(saved, 2)
        os.close(saved)
        os.close(null)
    return pybullet


class BoundClient:
    """One PyBullet physics server (DIRECT or GUI) with every builtin pre-bound to its id."""

    def __init__(self, connection_mode: int | None = None) -> None:
        pybullet = import_pybullet()

        self._pybullet = pybullet
        self._pid = os.getpid()
        mode = pybullet.DIRECT if connection_mode is None else connection_mode
        self._client = pybullet.connect(mode)
        if self._client < 0:
            raise RuntimeError("PyBullet could not create a physics server")
        for name, attribute in vars(pybullet).items():
            if name.startswith("_") or name in ("connect", "disconnect") or not inspect.isbuiltin(attribute):
                continue
            setattr(self, name, functools.partial(attribute, physicsClientId=self._client))

    @property
    def client_id(self) -> int:
        return self._client

    def __getattr__(self, name: str):
        """Only reached for what was not bound: PyBullet's constants and non-builtin helpers."""
        if name.startswith("_"):
            raise AttributeError(name)
        return getattr(self._pybullet, name)

    def disconnect(self) -> None:
        if self._client >= 0:
            client, self._client = self._client, -1
            self._pybullet.disconnect(physicsClientId=client)

    def __del__(self) -> None:
        if getattr(self, "_client", -1) >= 0 and self._pid == os.getpid():
            try:
                self.disconnect()
            except Exception:  # the server is already gone (interpreter shutdown)
                pass
