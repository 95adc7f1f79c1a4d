#!/usr/bin/env bash
# Scaling and memory of parvo (README "Scaling and memory"): frame time
# against resolution and thread count (the receding plane, trilinear),
# against triangle count (bench/scenes.c's mesh at 1k to 1M triangles,
# beside Mesa llvmpipe), and the peak resident memory of the 1024x1024
# trilinear scene against the bytes of its buffers and textures.
#
#   bench/scaling.sh            # builds what it needs, prints markdown tables
#   FRAMES=9 bench/scaling.sh   # fewer frames per run
#
# Needs cargo, a C compiler and Mesa's OSMesa/GLU development files (for the
# triangle rows; without them only parvo's rows print), and /usr/bin/time.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
frames=${FRAMES:-21}
target=${CARGO_TARGET_DIR:-$root/target}
build=${BUILD_DIR:-$target/bench-scaling}
mkdir -p "$build"

cargo build --release -p parvo-cli -p parvo-gl >&2
parvo="$target/release/parvo"
lib="$target/release"
cc -O2 bench/scenes.c -o "$build/scenes_parvo" -L"$lib" -lparvo_gl -Wl,-rpath,"$lib" -lm
mesa=""
if cc -O2 bench/scenes.c -o "$build/scenes_mesa" -lOSMesa -lGLU -lm 2>/dev/null; then
    mesa="$build/scenes_mesa"
fi

median_ms() { sed -E 's/.*median ([0-9.]+) ms.*/\1/'; }

echo "- date: $(date -u '+%Y-%m-%d %H:%M UTC'); CPU: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), nproc $(nproc)"
echo "- parvo kernels: $("$parvo" bench fill-flat --frames 1 --size 64 | sed -E 's/.*threads, ([A-Za-z0-9]+) kernels.*/\1/')"
echo
echo "### Frame time against resolution (plane-trilinear, ms per frame, median of $frames)"
echo
echo "| size | 1 thread | 2 threads | Mpix/s drawn at 2 threads |"
echo "|---|---:|---:|---:|"
for size in 256 512 1024 2048 4096; do
    one=$(RAYON_NUM_THREADS=1 "$parvo" bench plane-trilinear --frames "$frames" --size "$size")
    two=$(RAYON_NUM_THREADS=2 "$parvo" bench plane-trilinear --frames "$frames" --size "$size")
    rate=$(echo "$two" | sed -E 's/.*, ([0-9.]+) Mpix\/s drawn.*/\1/')
    echo "| ${size}² | $(echo "$one" | median_ms) | $(echo "$two" | median_ms) | $rate |"
done
echo
echo "### Frame time against triangle count (mesh: glDrawElements, 1024², ms per frame)"
echo
echo "| triangles | parvo 1 thread | parvo 2 threads | llvmpipe 1 thread | llvmpipe 2 threads |"
echo "|---:|---:|---:|---:|---:|"
for grid in 22 71 224 707; do
    tris=$((2 * grid * grid))
    row="| $tris"
    for n in 1 2; do
        row="$row | $(RAYON_NUM_THREADS=$n "$build/scenes_parvo" mesh --grid "$grid" --frames "$frames" | awk '/^RESULT/ {print $3}')"
    done
    for n in 1 2; do
        if [[ -n $mesa ]]; then
            row="$row | $(GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=$n "$mesa" mesh --grid "$grid" --frames "$frames" | awk '/^RESULT/ {print $3}')"
        else
            row="$row | —"
        fi
    done
    echo "$row |"
done
echo
echo "### Peak memory of the 1024² trilinear scene"
echo
rss=$( { /usr/bin/time -v "$parvo" bench plane-trilinear --frames 5 >/dev/null; } 2>&1 | awk -F: '/Maximum resident/ {gsub(/ /, "", $2); print $2}')
base=$( { /usr/bin/time -v "$parvo" bench fill-flat --frames 1 --size 16 >/dev/null; } 2>&1 | awk -F: '/Maximum resident/ {gsub(/ /, "", $2); print $2}')
# Colour (RGBA8) + depth (f32) of 1024², and the 256² RGBA8 texture with
# its pyramid (4/3 of level 0).
buffers=$(( (1024 * 1024 * 8 + 256 * 256 * 4 * 4 / 3) / 1024 ))
echo "| | KiB |"
echo "|---|---:|"
echo "| peak resident set, \`parvo bench plane-trilinear --frames 5\` | $rss |"
echo "| the same program at 16² untextured (code, libraries, thread stacks) | $base |"
echo "| framebuffer (colour + depth) and texture pyramid | $buffers |"
echo "| peak above the program's own | $((rss - base)) ($(awk -v a=$((rss - base)) -v b=$buffers 'BEGIN {printf "%.2f", a / b}')x the buffers) |"
