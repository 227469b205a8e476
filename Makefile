# QDE: one Makefile for the literate program.
#   make setup   Debian packages (apt-get when root, else the command is printed) and .venv with pinned packages
#   make tangle  write the code of src.w and chapters/*.w into build/ (unchanged files are not rewritten)
#   make pdf     weave and typeset the thesis: build/thesis.pdf
#   make test    setup, tangle, check the tangled code, pytest, the nuweb conformance corpus
#   make run     setup, tangle, start the editor on the demo (no display: a screenshot instead)
#   make bench   the benchmarks; CSV files in build/bench/
#   make mutate  mutation testing: every plausible bug of the table must make a test fail
#   make clean   remove build/

SHELL   := /bin/bash
PYTHON  := .venv/bin/python
NUWEB   := python3 tools/nuweb.py
SHARED  ?= ../shared
BUILD   := build

# Debian packages: TeX for the thesis, Mesa (llvmpipe, EGL) for headless rendering, Xvfb for Qt windows.
DEBIAN_PACKAGES := texlive-latex-base texlive-latex-recommended texlive-fonts-recommended lmodern \
	libegl1 libegl-mesa0 libgl1-mesa-dri libgl1 libopengl0 libglx-mesa0 \
	xvfb xauth libxcb-icccm4 libxcb-keysyms1 libxcb-xinerama0 libxcb-render-util0 libxcb-image0 \
	libxcb-randr0 libxcb-shape0 libxcb-xfixes0 libxcb-xkb1 libxkbcommon-x11-0 libfontconfig1 libdbus-1-3

.PHONY: setup debian-packages tangle check-tangle scenes pdf weave test run bench mutate clean

setup: debian-packages .venv/installed

debian-packages:
	@missing=$$(for p in $(DEBIAN_PACKAGES); do \
	    dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "setup: installing Debian packages:" $$missing; \
	    apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $$missing; \
	  else \
	    echo "setup: missing Debian packages; run as root:"; \
	    echo "  apt-get update && apt-get install -y --no-install-recommends" $$missing; exit 1; \
	  fi; \
	fi

.venv/installed: requirements.txt
	test -x $(PYTHON) || python3 -m venv .venv
	$(PYTHON) -m pip install -q --disable-pip-version-check -r requirements.txt
	touch $@

# Stock nuweb writes an @o file only into a folder that exists: the folders are made first, so
# that make NUWEB=nuweb tangle (or pdf) works for a reader who has nuweb 1.60 installed.
OUTPUT_FOLDERS = $(sort $(dir $(addprefix $(BUILD)/,$(shell sed -n 's/^@o \([^ ]*\).*/\1/p' src.w chapters/*.w))))

tangle:
	@mkdir -p $(OUTPUT_FOLDERS)
	@$(NUWEB) -t -p $(BUILD) src.w

# The bundled city (chapter "Bounding volumes") is generated from the tangled code; the
# generator rewrites the file only when its text changes.
scenes: setup tangle
	@PYTHONPATH=$(BUILD) $(PYTHON) -m qde.model.city $(BUILD)/qde/projects/city.json

# Tangled Python must compile and must hold no indentation-only lines; no fragment name may be
# defined twice, since nuweb would silently join the two definitions.
check-tangle: tangle
	@$(PYTHON) -m compileall -q $(BUILD)/qde >/dev/null
	@if grep -rn -E '^[[:space:]]+$$' --include='*.py' $(BUILD); then \
	  echo "check-tangle: indentation-only lines in tangled Python (a fragment ends in a newline)"; exit 1; fi
	@twice=$$(grep -h '^@[dD] ' src.w chapters/*.w | sed 's/^@[dD] //' | sort | uniq -d); \
	if [ -n "$$twice" ]; then echo "check-tangle: fragments defined twice: $$twice"; exit 1; fi

# What the thesis shows: the demo picture and the measurements of the benchmarks it quotes.
THESIS_INPUTS := $(BUILD)/demo.png $(BUILD)/editor.png $(BUILD)/animation-editor.png \
	$(BUILD)/bench/render.csv $(BUILD)/bench/compile.csv \
	$(BUILD)/bench/speed_error.csv $(BUILD)/bench/hard_cases.csv $(BUILD)/bench/editor.csv \
	$(BUILD)/figures/curves.pdf $(BUILD)/bench/player.csv $(BUILD)/figures/contact.png \
	$(BUILD)/figures/tracing.pdf $(BUILD)/figures/cells.pdf $(BUILD)/figures/layers.pdf \
	$(BUILD)/figures/demo-graph.pdf \
	$(BUILD)/bench/post.csv $(BUILD)/figures/post.png \
	$(BUILD)/figures/shadertoy.tex $(BUILD)/bench/shadertoy.csv $(BUILD)/bench/specialise.csv \
	$(BUILD)/bench/handwritten.csv $(BUILD)/bench/bounds.csv $(BUILD)/figures/bounds.pdf \
	$(BUILD)/figures/city.png \
	$(BUILD)/bench/targets.csv

# Weave and typeset until nuweb and LaTeX both stop asking for another run.
pdf: setup tangle scenes $(THESIS_INPUTS)
	@mkdir -p $(BUILD)
	@for pass in 1 2 3 4 5; do \
	  $(NUWEB) -r -o -p $(BUILD) src.w 2> $(BUILD)/weave.log || { cat $(BUILD)/weave.log; exit 1; }; \
	  (cd $(BUILD) && TEXINPUTS=$(CURDIR): pdflatex -interaction=nonstopmode -halt-on-error -jobname thesis $(CURDIR)/thesis.tex > pdflatex.out) \
	    || { tail -n 40 $(BUILD)/pdflatex.out; exit 1; }; \
	  if ! grep -q 'rerun' $(BUILD)/weave.log && ! grep -q -E 'Rerun to get|undefined references' $(BUILD)/thesis.log; then \
	    echo "pdf: $(BUILD)/thesis.pdf after $$pass passes"; exit 0; fi; \
	done; echo "pdf: references did not settle after 5 passes"; exit 1

# The tests of the chapters are tangled into build/tests; tests/ holds the harness and the
# nuweb tool's tests. The harness starts an X server for the window tests where there is none.
test: setup check-tangle scenes
	PYTHONPATH=$(BUILD):tests $(PYTHON) -m pytest -q -p harness tests $(BUILD)/tests
	@if [ -f $(SHARED)/nuweb-conformance/run.sh ]; then NUWEB='$(NUWEB)' sh $(SHARED)/nuweb-conformance/run.sh; \
	else echo "test: no nuweb conformance corpus at $(SHARED)/nuweb-conformance (a checkout on its own): skipped"; fi

RENDER_DEMO := PYTHONPATH=$(BUILD) $(PYTHON) -m qde.render $(BUILD)/qde/projects/demo.json --size 640x360 \
	-o $(BUILD)/demo.png

EDITOR := PYTHONPATH=$(BUILD) $(PYTHON) -m qde.editor $(BUILD)/qde/projects/demo.json

# With a display the editor opens on the demo; without one it says so, takes a picture of
# its window under a virtual X server of its own, renders the demo, and exits 0.
run: setup tangle scenes
	@if [ -n "$$DISPLAY$$WAYLAND_DISPLAY" ]; then $(EDITOR); else \
	  echo "run: no display (DISPLAY and WAYLAND_DISPLAY are unset): writing $(BUILD)/editor.png and $(BUILD)/demo.png instead"; \
	  $(EDITOR) --screenshot $(BUILD)/editor.png && $(RENDER_DEMO) && \
	  echo "run: wrote $(BUILD)/editor.png and $(BUILD)/demo.png"; fi

# The tangled code: measurements and pictures are made again when it changed (tangling keeps
# the modification time of unchanged files).
PACKAGE_FILES = $(shell find $(BUILD)/qde -type f \( -name '*.py' -o -name '*.glsl' -o -name '*.json' \) 2>/dev/null)

# The thesis shows the demo as QDE renders it, and the editor's window with the demo open.
$(BUILD)/demo.png: $(PACKAGE_FILES)
	$(RENDER_DEMO)

$(BUILD)/editor.png: $(PACKAGE_FILES)
	$(EDITOR) --screenshot $@

# The animation editor's chapter shows the window with the demo film, a node with keys selected.
$(BUILD)/animation-editor.png: $(PACKAGE_FILES)
	PYTHONPATH=$(BUILD) $(PYTHON) -m qde.editor.animation_figure $@

# Each benchmark writes its CSV into build/bench/ and names the machine it ran on.
BENCHMARKS := qde.bench.compile qde.bench.loading qde.bench.render qde.bench.speed_error \
	qde.bench.hard_cases qde.editor.benchmark qde.player.benchmark qde.bench.post \
	qde.bench.shadertoy qde.bench.specialise qde.bench.handwritten qde.bench.bounds \
	qde.bench.targets

bench: setup tangle scenes
	@mkdir -p $(BUILD)/bench
	$(PYTHON) tools/bench_nuweb.py
	@for b in $(BENCHMARKS); do echo "bench: $$b"; PYTHONPATH=$(BUILD) $(PYTHON) -m $$b || exit 1; done

# The thesis shows the measurements; they are made when missing or older than the code.
$(BUILD)/bench/editor.csv: $(PACKAGE_FILES)
	@mkdir -p $(BUILD)/bench
	PYTHONPATH=$(BUILD) $(PYTHON) -m qde.editor.benchmark

$(BUILD)/bench/player.csv: $(PACKAGE_FILES)
	@mkdir -p $(BUILD)/bench
	PYTHONPATH=$(BUILD) $(PYTHON) -m qde.player.benchmark

# The figures of the chapters are drawn from the code they show, each by its module: the
# contact sheet is twelve frames of the demo film, exported by the player and tiled; the
# post-processing chapter shows the demo before and after its chain of effects; the
# Shadertoy chapter prints the shader that QDE exports of its small sampler scene.
FIGURE_MODULE_curves.pdf := qde.bench.curve_plots
FIGURE_MODULE_tracing.pdf := qde.bench.tracing_figure
FIGURE_MODULE_layers.pdf := qde.bench.layers
FIGURE_MODULE_demo-graph.pdf := qde.bench.graph_figure
FIGURE_MODULE_cells.pdf := qde.bench.cells_figure
FIGURE_MODULE_contact.png := qde.player.contact
FIGURE_MODULE_post.png := qde.bench.post_figure
FIGURE_MODULE_shadertoy.tex := qde.bench.shadertoy_listing
FIGURES_FROM_CODE := $(patsubst FIGURE_MODULE_%,$(BUILD)/figures/%,$(filter FIGURE_MODULE_%,$(.VARIABLES)))

$(FIGURES_FROM_CODE): $(PACKAGE_FILES)
	@mkdir -p $(@D)
	PYTHONPATH=$(BUILD) $(PYTHON) -m $(FIGURE_MODULE_$(@F)) $@

# The chapter on bounding volumes shows the generated city as the command line renders it.
$(BUILD)/figures/city.png: $(PACKAGE_FILES)
	@mkdir -p $(@D)
	PYTHONPATH=$(BUILD) $(PYTHON) -m qde.render $(BUILD)/qde/projects/city.json --size 640x360 -o $@

# The chapter on bounding volumes plots the frame rates that its benchmark measured.
$(BUILD)/figures/bounds.pdf: $(BUILD)/bench/bounds.csv
	@mkdir -p $(BUILD)/figures
	PYTHONPATH=$(BUILD) $(PYTHON) -m qde.bench.bounds_figure $@

# The targets of interactive speed are gathered from the tables of the benchmarks that
# measure them; the compile benchmark writes the compile times into compile_edit.csv.
$(BUILD)/bench/targets.csv: $(BUILD)/bench/handwritten.csv $(BUILD)/bench/specialise.csv \
		$(BUILD)/bench/bounds.csv $(BUILD)/bench/compile.csv
	PYTHONPATH=$(BUILD) $(PYTHON) -m qde.bench.targets

$(BUILD)/bench/%.csv: $(PACKAGE_FILES)
	@mkdir -p $(BUILD)/bench
	PYTHONPATH=$(BUILD) $(PYTHON) -m qde.bench.$*

# Mutation testing (chapter "Tests against the truth"): each bug of the table in a copy of the
# tangled tree, with the tests that cover it; about five minutes. The table of a run in which
# every bug was caught is kept in chapters/mutate-results.tex, which the thesis shows.
mutate: setup tangle
	PYTHONPATH=$(BUILD) $(PYTHON) -m qde.bench.mutate
	@cp $(BUILD)/bench/mutate.tex chapters/.mutate-results.tex.tmp && \
	  mv chapters/.mutate-results.tex.tmp chapters/mutate-results.tex && \
	  echo "mutate: kept the table in chapters/mutate-results.tex"

clean:
	rm -rf $(BUILD)
