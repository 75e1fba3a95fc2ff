"""Where pip downloads from: its index URL, proxy, CA bundle and timeout.

htask fetches ConceptNet 4 from the Python package index (see
:mod:`htask.ontology.conceptnet4`).  A machine that can ``pip install`` has an
index it trusts - often a mirror, behind a proxy, with a private CA - so the
fetch reads pip's own configuration rather than assuming pypi.org.  The rules
are pip's: configuration files in pip's order (global, user, site, then the
file ``PIP_CONFIG_FILE`` names), the ``[global]`` section overridden by
``[install]``, and ``PIP_*`` environment variables over every file.  Only the
four settings a download needs are read; pip itself is never imported (its
internals are not an API).
"""

from __future__ import annotations

import configparser
import os
import ssl
import sys
import urllib.request
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

DEFAULT_INDEX_URL = "https://pypi.org/simple"
DEFAULT_TIMEOUT_S = 60.0

# setting -> (names in a config file, environment variables), later names winning.
_KEYS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "index_url": (("index-url", "i"), ("PIP_INDEX_URL",)),
    "proxy": (("proxy",), ("PIP_PROXY",)),
    "cert": (("cert",), ("PIP_CERT",)),
    "timeout": (("default-timeout", "timeout"), ("PIP_DEFAULT_TIMEOUT", "PIP_TIMEOUT")),
}
_SECTIONS = ("global", "install")


@dataclass(frozen=True)
class IndexSettings:
    """What a download from the package index needs to know."""

    index_url: str = DEFAULT_INDEX_URL
    proxy: str | None = None
    cert: str | None = None
    timeout_s: float = DEFAULT_TIMEOUT_S

    def opener(self) -> urllib.request.OpenerDirector:
        """A urllib opener that uses pip's proxy (else the ``*_proxy`` variables) and CA bundle."""
        handlers: list[urllib.request.BaseHandler] = []
        if self.proxy:
            handlers.append(urllib.request.ProxyHandler({"http": self.proxy, "https": self.proxy}))
        if self.cert:
            handlers.append(urllib.request.HTTPSHandler(context=ssl.create_default_context(cafile=self.cert)))
        return urllib.request.build_opener(*handlers)


def config_files(environ: Mapping[str, str] | None = None) -> list[Path]:
    """pip's configuration files, lowest priority first (those that do not exist included)."""
    env = os.environ if environ is None else environ
    explicit = env.get("PIP_CONFIG_FILE")
    if explicit == os.devnull:
        return []
    xdg_dirs = env.get("XDG_CONFIG_DIRS") or "/etc/xdg"
    files = [Path(d) / "pip" / "pip.conf" for d in xdg_dirs.split(os.pathsep) if d]
    files.append(Path("/etc/pip.conf"))
    home = Path(env.get("HOME") or Path.home())
    files.append(home / ".pip" / "pip.conf")
    files.append(Path(env.get("XDG_CONFIG_HOME") or home / ".config") / "pip" / "pip.conf")
    files.append(Path(sys.prefix) / "pip.conf")
    if explicit:
        files.append(Path(explicit))
    return files


def load(environ: Mapping[str, str] | None = None, files: list[Path] | None = None) -> IndexSettings:
    """The settings pip would use for ``pip install`` here."""
    env = os.environ if environ is None else environ
    values: dict[str, str] = {}
    for path in config_files(env) if files is None else files:
        parser = configparser.RawConfigParser()
        try:
            parser.read(path, encoding="utf-8")
        except (configparser.Error, OSError, UnicodeDecodeError):
            continue  # pip would refuse the file too; the defaults still let a user fetch
        for section in _SECTIONS:
            if not parser.has_section(section):
                continue
            for setting, (names, _env) in _KEYS.items():
                for name in names:
                    if parser.has_option(section, name):
                        values[setting] = parser.get(section, name).strip()
    for setting, (_names, variables) in _KEYS.items():
        for variable in variables:
            if env.get(variable):
                values[setting] = env[variable].strip()
    timeout = DEFAULT_TIMEOUT_S
    try:
        timeout = float(values.get("timeout", timeout))
    except ValueError:
        pass
    index = values.get("index_url") or DEFAULT_INDEX_URL
    # pip accepts a whitespace-separated list only for extra-index-url; index-url is one URL.
    return IndexSettings(index_url=index.split()[0], proxy=values.get("proxy") or None,
                         cert=values.get("cert") or None, timeout_s=timeout)
