"""The Pattern part-of-speech tagger (shipped in textblob), loaded without NLTK.

``textblob``'s package ``__init__`` imports its whole API, which imports all of
NLTK (half a second to three seconds per process: NLTK's own package init
pulls in SciPy's statistics).  The tagger itself lives in two modules that
need neither, ``textblob._text`` and ``textblob.en``.  So they are imported
under a bare stand-in for the package (the real package folder as its path,
no ``__init__`` run), and the stand-in is removed again: a later ``import
textblob`` runs the real ``__init__`` and finds the two modules already loaded.
"""

from __future__ import annotations

import importlib.util
import sys
import types
from functools import lru_cache
from typing import Any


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
    return parser


def tag(tokens: list[str]) -> list[tuple[str, str]]:
    """(token, Penn Treebank tag) for each token, tagged in context."""
    return [(str(t), str(p)) for t, p in english_parser().find_tags(tokens)] if tokens else []
