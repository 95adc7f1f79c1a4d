# The gallery examples, built against Mesa and against parvo.
#
#   make            build both: build/mesa/NAME and build/parvo/NAME
#   make render     run both, writing build/NAME.mesa.ppm and build/NAME.parvo.ppm
#                   (render-mesa, render-parvo: one of them)
#   make png        the rendered PPMs as PNG too (needs python3 with PIL)
#   make clean
#
# parvo's library comes from `cargo build --release -p parvo-gl` (PARVO_LIB
# overrides the directory); Mesa's from libosmesa6-dev and libglu1-mesa-dev.
# GALLIUM_DRIVER=softpipe or llvmpipe picks Mesa's driver for `make render`.

EXAMPLES  := projector texgen_stripes sphere_map light_map dot3 \
             lecture_orange bump_vs_plain per_pixel_lighting \
             shadow_map cube_map_reflection env_map_from_scene \
             lit_lists bezier_surface picking bitmapped_text \
             stencil_reflection fogged_landscape
CC        ?= cc
CFLAGS    ?= -std=c99 -O2 -Wall -Wextra
PARVO_LIB ?= $(abspath ../target/release)
SIZE      ?= 512

MESA_BIN  := $(EXAMPLES:%=build/mesa/%)
PARVO_BIN := $(EXAMPLES:%=build/parvo/%)

.PHONY: all mesa parvo render render-mesa render-parvo png clean
all: mesa parvo
mesa: $(MESA_BIN)
parvo: $(PARVO_BIN)

build/mesa/%: %.c example.h parvo_ext.h shapes.h
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $< -o $@ -lOSMesa -lGLU -lm

build/parvo/%: %.c example.h parvo_ext.h shapes.h $(PARVO_LIB)/libparvo_gl.so
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $< -o $@ -L$(PARVO_LIB) -lparvo_gl -Wl,-rpath,$(PARVO_LIB) -lm

$(PARVO_LIB)/libparvo_gl.so:
	cd .. && cargo build --release -p parvo-gl

render: render-mesa render-parvo
render-mesa: $(EXAMPLES:%=build/%.mesa.ppm)
render-parvo: $(EXAMPLES:%=build/%.parvo.ppm)

# The programs with parvo extensions keep their own aspect (SIZE is not
# passed; under Mesa they draw their GL-only fallback), and so do the
# gallery's wide pictures.
OWN_SIZE := lecture_orange bump_vs_plain per_pixel_lighting \
            shadow_map cube_map_reflection env_map_from_scene \
            lit_lists fogged_landscape
size_of = $(if $(filter $(1),$(OWN_SIZE)),,$(SIZE))

build/%.mesa.ppm: build/mesa/%
	$< $@ $(call size_of,$*)

build/%.parvo.ppm: build/parvo/%
	$< $@ $(call size_of,$*)

png:
	python3 -c 'import sys; from PIL import Image; [Image.open(f).save(f[:-4] + ".png") for f in sys.argv[1:]]' build/*.ppm

clean:
	rm -rf build
