"""``htask ontology fetch-conceptnet`` against a local HTTP server: resume with Range, checksum."""

from __future__ import annotations

import gzip
import hashlib
import http.server
import re
import threading
from pathlib import Path

import pytest

from htask.core.errors import StoreError
from htask.ontology import fetch

PAYLOAD = gzip.compress(
    b"".join(
        f"/a/[/r/IsA/,/c/en/w{i}/,/c/en/thing/]\t/r/IsA\t/c/en/w{i}\t/c/en/thing\t{{\"weight\": 1.0}}\n".encode()
        for i in range(3000)
    )
)


class _Handler(http.server.BaseHTTPRequestHandler):
    """Serves PAYLOAD, honouring ``Range: bytes=N-`` unless the server says not to."""

    honour_range = True
    ranges_seen: list[str] = []

    def do_GET(self) -> None:  # noqa: N802
        header = self.headers.get("Range")
        match = re.fullmatch(r"bytes=(\d+)-", header or "")
        if header:
            type(self).ranges_seen.append(header)
        if match and self.honour_range:
            start = int(match.group(1))
            self.send_response(206)
            self.send_header("Content-Range", f"bytes {start}-{len(PAYLOAD) - 1}/{len(PAYLOAD)}")
            body = PAYLOAD[start:]
        else:
            self.send_response(200)
            body = PAYLOAD
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)

    def log_message(self, *args: object) -> None:
        pass


@pytest.fixture
def server():  # noqa: ANN201
    _Handler.ranges_seen = []
    _Handler.honour_range = True
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), _Handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}/conceptnet-assertions.csv.gz"
    httpd.shutdown()
    httpd.server_close()


SHA = hashlib.sha256(PAYLOAD).hexdigest()


def test_resumes_a_partial_download_and_verifies(server: str, tmp_path: Path) -> None:
    out = tmp_path / "cn.csv.gz"
    (tmp_path / "cn.csv.gz.part").write_bytes(PAYLOAD[:1000])
    seen: list[float] = []
    result = fetch.fetch(server, out, expected_sha256=SHA, progress=lambda p, d, t: seen.append(d))
    assert _Handler.ranges_seen == ["bytes=1000-"]
    assert result.resumed_from == 1000 and result.sha256 == SHA and out.read_bytes() == PAYLOAD
    assert seen[-1] == len(PAYLOAD) and not (tmp_path / "cn.csv.gz.part").exists()
    assert (tmp_path / "cn.csv.gz.sha256").read_text().split()[0] == SHA
    # The downloaded file is a ConceptNet file the importer reads.
    from htask.ontology.conceptnet_source import ConceptNetReader

    assert sum(1 for _ in ConceptNetReader(out).assertions()) == 3000


def test_server_ignoring_range_restarts_cleanly(server: str, tmp_path: Path) -> None:
    _Handler.honour_range = False
    out = tmp_path / "cn.csv.gz"
    (tmp_path / "cn.csv.gz.part").write_bytes(b"garbage")
    result = fetch.fetch(server, out)
    assert result.resumed_from == 0 and out.read_bytes() == PAYLOAD and result.sha256 == SHA


def test_checksum_mismatch_is_an_error(server: str, tmp_path: Path) -> None:
    out = tmp_path / "cn.csv.gz"
    with pytest.raises(StoreError, match="checksum mismatch"):
        fetch.fetch(server, out, expected_sha256="0" * 64)
    assert not out.exists() and not (tmp_path / "cn.csv.gz.part").exists()


def test_cli_fetch(cli, server: str, tmp_path: Path) -> None:  # noqa: ANN001
    out = tmp_path / "cli.csv.gz"
    result = cli("ontology", "fetch-conceptnet", "--source", "conceptnet5", "--url", server, "--output", out, "--sha256", SHA)
    assert result.code == 0, result.stderr
    assert SHA in result.stdout and out.read_bytes() == PAYLOAD
    # A second run finds the verified file and downloads nothing.
    before = len(_Handler.ranges_seen)
    result = cli("ontology", "fetch-conceptnet", "--source", "conceptnet5", "--url", server, "--output", out, "--sha256", SHA)
    assert result.code == 0 and len(_Handler.ranges_seen) == before


def test_unreachable_server_is_a_store_error(tmp_path: Path) -> None:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    with pytest.raises(StoreError, match="download of"):
        fetch.fetch(f"http://127.0.0.1:{port}/x.gz", tmp_path / "x.gz", timeout=5)
