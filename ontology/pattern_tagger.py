"""The Pattern part-of-speech tagger (shipped in textblob), loaded without NLTK.

``textblob``'s package ``__init__`` imports its whole API, which imports all of
NLTK (half a second to three seconds per process: NLTK's own package init
pulls in SciPy's statistics).  The tagger itself lives in two modules that
need neither, ``textblob._text`` and ``textblob.en``.  So they are imported
under a bare stand-in for the package (the real package folder as its path,
no ``__init__`` run), and the stand-in is removed again: a later ``import
textblob`` runs the real ``__init__`` and finds the two modules already loaded.

Its lexicon (94,000 ``word tag`` lines) is parsed on first use, about 0.15 s
of every process that tags.  A copy of the parsed dictionary is kept in the
cache folder (``<cache>/tagger/lexicon.marshal``, about 1.4 MB, read in 0.05 s)
and used while the lexicon file's path, size and time match the copy's; the
file stays the source of truth.
"""

from __future__ import annotations

import importlib.util
import marshal
import os
import sys
import types
from functools import lru_cache
from pathlib import Path
from typing import Any

_LEXICON_COPY = Path("tagger") / "lexicon.marshal"


@lru_cache(maxsize=1)
def english_parser() -> Any:
    """``textblob.en.parser``: ``find_tags(tokens)`` gives Penn Treebank tags."""
    if "textblob" in sys.modules or "textblob.en" in sys.modules:
        from textblob.en import parser

        return parser
    spec = importlib.util.find_spec("textblob")
    if spec is None or spec.submodule_search_locations is None:
        raise ModuleNotFoundError("textblob is not installed", name="textblob")
    stand_in = types.ModuleType("textblob")
    stand_in.__path__ = list(spec.submodule_search_locations)
    sys.modules["textblob"] = stand_in
    try:
        from textblob.en import parser
    finally:
        if sys.modules.get("textblob") is stand_in:
            del sys.modules["textblob"]
    _fill_lexicon(parser.lexicon)
    return parser


def _lexicon_key(path: str) -> list[Any]:
    info = os.stat(path)
    return [os.path.abspath(path), info.st_size, info.st_mtime_ns]


def _fill_lexicon(lexicon: Any) -> None:
    """Fill textblob's lazy lexicon from the cached copy, or parse it and write the copy.

    A missing, stale or unreadable copy costs only the parse; a cache folder
    that cannot be written costs it every time, silently.
    """
    from htask.ontology.wordnet_source import cache_dir

    if dict.__len__(lexicon):
        return  # already loaded
    try:
        key = _lexicon_key(lexicon.path)
    except OSError:
        return  # textblob reports its own missing file when it tags
    copy = cache_dir() / _LEXICON_COPY
    try:
        with open(copy, "rb") as fp:
            stored_key, entries = marshal.loads(fp.read())  # marshal.load(fp) reads in small pieces: 4x slower
        if stored_key == key and isinstance(entries, dict) and entries:
            dict.update(lexicon, entries)
            return
    except (OSError, EOFError, ValueError, TypeError):
        pass
    len(lexicon)  # textblob parses the file on first use
    try:
        copy.parent.mkdir(parents=True, exist_ok=True)
        tmp = copy.with_name(f".{copy.name}.{os.getpid()}")
        with open(tmp, "wb") as fp:
            fp.write(marshal.dumps([key, dict(lexicon)]))
        os.replace(tmp, copy)
    except OSError:
        pass


def tag(tokens: list[str]) -> list[tuple[str, str]]:
    """(token, Penn Treebank tag) for each token, tagged in context."""
    return [(str(t), str(p)) for t, p in english_parser().find_tags(tokens)] if tokens else []
