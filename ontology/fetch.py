"""``htask ontology fetch-conceptnet``: download the ConceptNet assertions dump.

The official dump is about 500 MB, so the download resumes: bytes go to
``<output>.part`` and a later run asks the server for the rest with an HTTP
``Range`` header (a server that ignores it sends everything again, and the
part file starts over).  The finished file's sha256 is checked against
``--sha256`` when given and recorded in ``<output>.sha256`` (``sha256sum``
format); only a complete, verified file is renamed to ``<output>``.
"""

from __future__ import annotations

import hashlib
import http.client
import os
import re
import urllib.error
import urllib.request
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from htask.core.errors import StoreError

DEFAULT_URL = "https://s3.amazonaws.com/conceptnet/downloads/2019/edges/conceptnet-assertions-5.7.0.csv.gz"
_BLOCK = 1 << 16
_RANGE_TOTAL = re.compile(r"bytes\s+(\d+)-(\d+)/(\d+|\*)")


@dataclass(frozen=True)
class FetchResult:
    path: Path
    sha256: str
    size: int
    resumed_from: int  # bytes already on disk when this run started (0: a fresh download)


def default_output(url: str) -> Path:
    from htask.ontology.wordnet_source import cache_dir

    name = url.rstrip("/").rsplit("/", 1)[-1] or "conceptnet-assertions.csv.gz"
    return cache_dir() / "conceptnet" / name


def _hash_file(path: Path, digest: "hashlib._Hash") -> None:
    with open(path, "rb") as fp:
        for block in iter(lambda: fp.read(1 << 20), b""):
            digest.update(block)


def recorded_sum(output: Path) -> str | None:
    """The sha256 a finished download recorded beside ``output`` (None: no finished download)."""
    record = output.with_name(output.name + ".sha256")
    try:
        return record.read_text(encoding="utf-8").split()[0]
    except (OSError, IndexError):
        return None


def fetch(
    url: str,
    output: Path | None = None,
    *,
    expected_sha256: str | None = None,
    progress: Callable[[str, float, float | None], None] | None = None,
    timeout: float = 60.0,
    opener: urllib.request.OpenerDirector | None = None,
) -> FetchResult:
    """Download ``url`` to ``output`` (resuming a ``.part`` file); StoreError on any failure.

    ``opener`` carries a proxy and CA bundle (pip's, for the package index);
    without one, urllib's defaults apply (the ``*_proxy`` variables).
    """
    output = Path(output) if output is not None else default_output(url)
    output.parent.mkdir(parents=True, exist_ok=True)
    expected = expected_sha256.lower() if expected_sha256 else None
    if output.exists():
        recorded = recorded_sum(output)
        if recorded and (expected is None or recorded == expected):
            return FetchResult(output, recorded, output.stat().st_size, output.stat().st_size)
    part = output.with_name(output.name + ".part")
    have = part.stat().st_size if part.exists() else 0
    request = urllib.request.Request(url, headers={"User-Agent": "htask"})
    if have:
        request.add_header("Range", f"bytes={have}-")
    digest = hashlib.sha256()
    resumed_from = 0
    try:
        response = (opener or urllib.request.build_opener()).open(request, timeout=timeout)
    except urllib.error.HTTPError as exc:
        if exc.code == 416 and have:  # the part file already holds everything
            response = None
        else:
            raise StoreError(f"download of {url} failed: HTTP {exc.code} {exc.reason}") from exc
    except (urllib.error.URLError, OSError, http.client.HTTPException) as exc:
        raise StoreError(f"download of {url} failed: {getattr(exc, 'reason', exc)}") from exc
    if response is None:
        _hash_file(part, digest)
        resumed_from = have
    else:
        with response:
            total: int | None = None
            if response.status == 206:
                match = _RANGE_TOTAL.match(response.headers.get("Content-Range", ""))
                if not match or int(match.group(1)) != have:
                    raise StoreError(f"download of {url} failed: the server resumed at the wrong offset")
                total = int(match.group(3)) if match.group(3) != "*" else None
                _hash_file(part, digest)
                resumed_from = have
                mode = "ab"
            else:  # 200: the whole file again (the server ignored Range, or nothing was there)
                length = response.headers.get("Content-Length")
                total = int(length) if length and length.isdigit() else None
                have = 0
                mode = "wb"
            done = have
            try:
                with open(part, mode) as fp:
                    for block in iter(lambda: response.read(_BLOCK), b""):
                        fp.write(block)
                        digest.update(block)
                        done += len(block)
                        if progress is not None:
                            progress("download", done, total)
            except (OSError, http.client.HTTPException) as exc:
                raise StoreError(f"download of {url} interrupted at {done:,} bytes ({exc}); run again to resume") from exc
            if total is not None and done != total:
                raise StoreError(f"download of {url} stopped at {done:,} of {total:,} bytes; run again to resume")
    sha = digest.hexdigest()
    if expected is not None and sha != expected:
        part.unlink(missing_ok=True)
        raise StoreError(f"checksum mismatch for {url}: got sha256 {sha}, expected {expected} (partial file removed)")
    os.replace(part, output)
    record = output.with_name(output.name + ".sha256")
    record.write_text(f"{sha}  {output.name}\n", encoding="utf-8")
    return FetchResult(output, sha, output.stat().st_size, resumed_from)
