# Two entry points (see README): `make demo` and `make test`.
# Both set everything up from a fresh Debian machine: system packages, a virtual
# environment in .venv, and htask installed in it (editable).

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
SUDO   := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
# Debian packages: WordNet 3.0 (database + sense index) for the semantic memory,
# venv support for the interpreter.
APT_PACKAGES := python3-venv python3-dev wordnet-base wordnet-sense-index

.PHONY: demo test setup test-setup system-deps golden bench clean

demo: setup
	$(BIN)/htask say "I am hungry"

# The suite runs on every core, at most four (pytest-xdist): each test process holds its own
# WordNet reader and walk graphs, about 1.5 GB; the stores are built once for all of them.
test: test-setup
	$(BIN)/python -m pytest -q -n auto --maxprocesses 4

# The demo needs htask alone; the suite and the benches also need the test tools (pytest, hypothesis ...).
setup: system-deps $(VENV)/.installed
test-setup: setup $(VENV)/.test-installed

system-deps: $(VENV)/.system-deps

$(VENV)/.system-deps:
	@if [ ! -f /usr/share/wordnet/data.noun ] || [ ! -f /usr/share/wordnet/index.sense ] || ! $(PYTHON) -c 'import venv, ensurepip' 2>/dev/null; then \
		$(SUDO) apt-get update -qq && $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $(APT_PACKAGES); \
	fi
	@mkdir -p $(VENV) && touch $@

$(VENV)/.installed: pyproject.toml $(VENV)/.system-deps
	@[ -x $(BIN)/python ] || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e .
	@# An editable install leaves htask's own modules uncompiled; compile them now, as pip does
	@# for a wheel, so no command pays for it (PYTHONDONTWRITEBYTECODE would make every one pay).
	$(BIN)/python -m compileall -q agent bench cli core ontology recipes robot > /dev/null
	@touch $@

$(VENV)/.test-installed: $(VENV)/.installed
	$(BIN)/python -m pip install -q -e '.[test]'
	@touch $@

# Regenerate every golden output (tests/golden/); review the diff before committing.
golden: test-setup
	HTASK_REGENERATE_GOLDEN=1 $(BIN)/python -m pytest -q tests

bench: test-setup
	$(BIN)/python -m bench

clean:
	rm -rf $(VENV) build dist *.egg-info .pytest_cache
