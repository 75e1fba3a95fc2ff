"""The labelled development remarks (``bench/data/remarks.tsv``) and their seeded held-out third.

The file's header records how it was written (by hand, before any of it was
scored, append-only).  A remark is *held out* when
``int(sha256(f"{SPLIT_SEED}:{remark}"), 16) % 3 == 0``: the split depends only
on the remark's text, so appending rows never moves an existing remark from
one side to the other.  Held-out remarks are scored only to report; the
calibration (:mod:`bench.calibrate_policy`) fits on the rest.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path

DATA = Path(__file__).resolve().parent / "data" / "remarks.tsv"
SPLIT_SEED = 11
FOLDS = 3
COLUMNS = ("scene", "label", "form", "remark")
NONE = "none"


@dataclass(frozen=True)
class Remark:
    """One labelled remark: where it is heard, what the person wants (a skill id or ``none``), its form."""

    scene: str
    label: str
    form: str
    text: str

    @property
    def held_out(self) -> bool:
        return is_held_out(self.text)


def is_held_out(text: str) -> bool:
    """Whether ``text`` belongs to the seeded held-out third (depends on the text alone)."""
    digest = hashlib.sha256(f"{SPLIT_SEED}:{text}".encode("utf-8")).hexdigest()
    return int(digest, 16) % FOLDS == 0


def read_remarks(path: Path = DATA) -> list[Remark]:
    """Every row of the file, in file order (comment lines and the column header skipped)."""
    rows: list[Remark] = []
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        if not line.strip() or line.startswith("#"):
            continue
        parts = line.split("\t")
        if tuple(parts) == COLUMNS:
            continue
        if len(parts) != len(COLUMNS):
            raise ValueError(f"{path}:{number}: expected {len(COLUMNS)} tab-separated columns, got {len(parts)}")
        rows.append(Remark(*parts))
    return rows


def development(path: Path = DATA) -> list[Remark]:
    """The two thirds that calibration may look at."""
    return [r for r in read_remarks(path) if not r.held_out]


def held_out(path: Path = DATA) -> list[Remark]:
    """The third scored only to report."""
    return [r for r in read_remarks(path) if r.held_out]


def main(argv: list[str]) -> None:
    """``python -m bench.remarks``: how many remarks per scene and label, on each side of the split."""
    from collections import Counter

    rows = read_remarks(Path(argv[0]) if argv else DATA)
    counts = Counter((r.scene, r.label, "held-out" if r.held_out else "development") for r in rows)
    print(f"{len(rows)} remarks in {DATA.name}: {sum(not r.held_out for r in rows)} development, "
          f"{sum(r.held_out for r in rows)} held out")
    for (scene, label, side), n in sorted(counts.items()):
        print(f"  {scene:13s} {label:9s} {side:12s} {n:4d}")


if __name__ == "__main__":
    import sys

    main(sys.argv[1:])
