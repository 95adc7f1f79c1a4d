#!/usr/bin/env bash
# parvo against Mesa llvmpipe, side by side: builds bench/scenes.c once
# against Mesa's OSMesa and once against parvo's C library, runs every row
# alternately (llvmpipe, parvo, llvmpipe, parvo, ...) for ROUNDS rounds at
# each thread count, and prints a markdown table of the medians over the
# rounds. See bench/README.md.
set -euo pipefail

usage() {
    cat <<'EOF'
usage: bench/vs-mesa.sh [--quick] [--rounds N] [--threads "1 2"] [--rows REGEX]
                        [--frames N] [--budget SECONDS] [--check] [--list]

  --quick          2 rounds, at most 10 frames / 0.3 s per run (unless given)
  --rounds N       rounds per row and thread count (default 5; env ROUNDS)
  --threads LIST   thread counts (default "1 2"; env THREADS): llvmpipe gets
                   LP_NUM_THREADS=n, parvo RAYON_NUM_THREADS=n
  --rows REGEX     only the rows whose name matches (grep -E), e.g. 'plane|mesh'
  --frames N       at most N timed frames per run (default 60)
  --budget S       stop a run after S seconds of timed frames, once it has
                   3 frames (default 1.5)
  --check          no timing: render one frame of each row with both, write
                   the PPMs under the build directory and print how far they
                   differ (bench/ppmdiff.c)
  --list           print the rows and exit

environment:
  PARVO_LIB_DIR    directory holding libparvo_gl.so; when unset the script
                   runs `cargo build --release -p parvo-gl` at the repository
                   root and uses ${CARGO_TARGET_DIR:-target}/release
  BUILD_DIR        where the bench programs, PPMs and tables go (default
                   target/bench-vs-mesa under the repository root)
  CC, CFLAGS       compiler and flags for the bench programs (cc, -O2)
EOF
}

die() {
    echo "vs-mesa.sh: $*" >&2
    exit 1
}

need_arg() {
    [[ $# -ge 2 && -n $2 ]] || die "$1 needs a value (see --help)"
}

QUICK=0 CHECK=0 LIST=0
OPT_ROUNDS=${ROUNDS:-} OPT_FRAMES= OPT_BUDGET= THREADS=${THREADS:-"1 2"} ROW_REGEX=.
while (($#)); do
    case $1 in
    --quick) QUICK=1 ;;
    --check) CHECK=1 ;;
    --list) LIST=1 ;;
    --rounds) need_arg "$@"; OPT_ROUNDS=$2; shift ;;
    --threads) need_arg "$@"; THREADS=$2; shift ;;
    --rows) need_arg "$@"; ROW_REGEX=$2; shift ;;
    --frames) need_arg "$@"; OPT_FRAMES=$2; shift ;;
    --budget) need_arg "$@"; OPT_BUDGET=$2; shift ;;
    -h | --help) usage; exit 0 ;;
    *) usage >&2; die "unknown argument: $1" ;;
    esac
    shift
done
if ((QUICK)); then
    ROUNDS=${OPT_ROUNDS:-2} FRAMES=${OPT_FRAMES:-10} BUDGET=${OPT_BUDGET:-0.3}
else
    ROUNDS=${OPT_ROUNDS:-5} FRAMES=${OPT_FRAMES:-60} BUDGET=${OPT_BUDGET:-1.5}
fi
[[ $ROUNDS =~ ^[1-9][0-9]*$ ]] || die "--rounds: not a positive integer: $ROUNDS"
[[ $FRAMES =~ ^[1-9][0-9]*$ ]] || die "--frames: not a positive integer: $FRAMES"
[[ $BUDGET =~ ^[0-9]*\.?[0-9]+$ ]] || die "--budget: not a number of seconds: $BUDGET"
for t in $THREADS; do
    [[ $t =~ ^[1-9][0-9]*$ ]] || die "--threads: not a positive integer: $t"
done
[[ -n ${THREADS// /} ]] || die "--threads: empty list"

BENCH=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$BENCH/.." && pwd)
BUILD=${BUILD_DIR:-$ROOT/target/bench-vs-mesa}
CC=${CC:-cc}
read -r -a CFLAGS_A <<<"${CFLAGS:--O2}"

# --- tools, Mesa, parvo ------------------------------------------------------
command -v "$CC" >/dev/null ||
    die "no C compiler '$CC' (Debian: apt-get install gcc libc6-dev)"
command -v awk >/dev/null || die "awk not found"
printf '#include <GL/gl.h>\n#include <GL/glext.h>\n#include <GL/glu.h>\n#include <GL/osmesa.h>\n' |
    "$CC" -E -x c - >/dev/null 2>&1 ||
    die "Mesa headers GL/osmesa.h or GL/glu.h not found (Debian: apt-get install --no-install-recommends libosmesa6-dev libglu1-mesa-dev)"
mkdir -p "$BUILD"
printf 'int main(void) { return 0; }\n' >"$BUILD/empty.c"
"$CC" "$BUILD/empty.c" -o "$BUILD/empty" -lOSMesa -lGLU -lm 2>/dev/null ||
    die "cannot link -lOSMesa -lGLU (Debian: apt-get install --no-install-recommends libosmesa6-dev libglu1-mesa-dev)"

BUILT_HERE=0
if [[ -z ${PARVO_LIB_DIR:-} ]]; then
    BUILT_HERE=1
    command -v cargo >/dev/null || die "cargo not found; install Rust or set PARVO_LIB_DIR to a directory holding libparvo_gl.so"
    echo "building parvo: cargo build --release -p parvo-gl" >&2
    (cd "$ROOT" && cargo build --release -p parvo-gl >&2) || die "cargo build --release -p parvo-gl failed"
    target=${CARGO_TARGET_DIR:-target}
    [[ $target == /* ]] || target=$ROOT/$target
    PARVO_LIB_DIR=$target/release
fi
[[ -f $PARVO_LIB_DIR/libparvo_gl.so ]] || die "no libparvo_gl.so in PARVO_LIB_DIR=$PARVO_LIB_DIR"
PARVO_LIB_DIR=$(cd "$PARVO_LIB_DIR" && pwd)

MESA_BIN=$BUILD/scenes_mesa PARVO_BIN=$BUILD/scenes_parvo
"$CC" "${CFLAGS_A[@]}" "$BENCH/scenes.c" -o "$MESA_BIN" -lOSMesa -lGLU -lm ||
    die "compiling scenes.c against Mesa failed"
"$CC" "${CFLAGS_A[@]}" "$BENCH/scenes.c" -o "$PARVO_BIN" \
    -L"$PARVO_LIB_DIR" -lparvo_gl -Wl,-rpath,"$PARVO_LIB_DIR" -lm ||
    die "compiling scenes.c against parvo failed"
"$CC" "${CFLAGS_A[@]}" "$BENCH/ppmdiff.c" -o "$BUILD/ppmdiff" || die "compiling ppmdiff.c failed"

# --- rows ---------------------------------------------------------------------
declare -A PARVO_ONLY=()
ROW_LIST=()
while read -r name flag; do
    grep -Eq -- "$ROW_REGEX" <<<"$name" || continue
    ROW_LIST+=("$name")
    [[ ${flag:-} == parvo-only ]] && PARVO_ONLY[$name]=1
done < <("$MESA_BIN" --list)
((${#ROW_LIST[@]})) || die "no row matches --rows '$ROW_REGEX' (rows: $("$MESA_BIN" --list | awk '{print $1}' | tr '\n' ' '))"
if ((LIST)); then
    printf '%s\n' "${ROW_LIST[@]}"
    exit 0
fi

mesa() { env -u RAYON_NUM_THREADS GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS="$1" "$MESA_BIN" "${@:2}"; }
parvo() { env -u LP_NUM_THREADS -u GALLIUM_DRIVER RAYON_NUM_THREADS="$1" "$PARVO_BIN" "${@:2}"; }

t0=${THREADS%% *}
t0=${t0:-1}
MESA_INFO=$(mesa "$t0" quad1-nearest --info --frames 1 --budget 0 | sed -n 's/^INFO //p') ||
    die "the Mesa build does not run"
[[ $MESA_INFO == *llvmpipe* ]] || die "Mesa did not give llvmpipe with GALLIUM_DRIVER=llvmpipe: $MESA_INFO"
PARVO_INFO=$(parvo "$t0" quad1-nearest --info --frames 1 --budget 0 | sed -n 's/^INFO //p') ||
    die "the parvo build does not run"

header() {
    echo "date: $START_DATE to $(date '+%H:%M:%S')"
    echo "load average (1, 5, 15 min; other work on the machine skews the times): $LOAD_AT_START at the start, $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown) at the end"
    echo "CPU: $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo 2>/dev/null | head -n1), nproc $(nproc)"
    echo "Mesa: $MESA_INFO${MESA_PKG:+ (package libosmesa6 $MESA_PKG)}"
    echo "parvo: $PARVO_INFO, $PARVO_LIB_DIR/libparvo_gl.so${PARVO_REV:+ ($PARVO_REV)}"
}
START_DATE=$(date '+%Y-%m-%d %H:%M:%S %Z (%z)')
LOAD_AT_START=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)
MESA_PKG=$(dpkg-query -W -f='${Version}' libosmesa6 2>/dev/null || true)
PARVO_REV=
((BUILT_HERE)) && PARVO_REV="built from $ROOT at commit $(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown), plus any uncommitted changes"

# --- --check: one frame each, compared ---------------------------------------
if ((CHECK)); then
    mkdir -p "$BUILD/check"
    {
        echo "## parvo vs Mesa llvmpipe: last frames compared"
        echo
        header | sed 's/^/- /'
        echo
        echo "| row | mean abs diff | max abs diff | % pixels off by > 8 | % pixels off by > 32 |"
        echo "|---|---|---|---|---|"
    }
    for row in "${ROW_LIST[@]}"; do
        ref=$row
        # EWA has no Mesa counterpart: compare it with llvmpipe's 16x anisotropy.
        [[ -n ${PARVO_ONLY[$row]:-} ]] && ref=plane-aniso16
        m=$BUILD/check/$ref-llvmpipe.ppm p=$BUILD/check/$row-parvo.ppm
        mesa "$t0" "$ref" --frames 1 --budget 0 --ppm "$m" >/dev/null || die "$ref failed on Mesa"
        parvo "$t0" "$row" --frames 1 --budget 0 --ppm "$p" >/dev/null || die "$row failed on parvo"
        d=$("$BUILD/ppmdiff" "$m" "$p") || die "ppmdiff $m $p failed"
        read -r _ mean max o8 o32 <<<"$d"
        label=$row
        [[ $ref != "$row" ]] && label="$row (vs llvmpipe $ref)"
        echo "| $label | $mean | $max | $o8 | $o32 |"
    done
    echo
    echo "PPMs in $BUILD/check/ (<row>-llvmpipe.ppm, <row>-parvo.ppm)"
    exit 0
fi

# --- timing ---------------------------------------------------------------------
declare -A MS=() VAL=() UNIT=()

# run ENGINE THREADS ROW: one run, its RESULT appended to MS and VAL.
run() {
    local engine=$1 t=$2 row=$3 out line ms value unit frames
    if ! out=$("$engine" "$t" "$row" --frames "$FRAMES" --budget "$BUDGET"); then
        die "$row failed on $engine (threads $t): $out"
    fi
    line=$(grep '^RESULT ' <<<"$out") || die "$row on $engine printed no RESULT line: $out"
    read -r _ _ ms value unit frames <<<"$line"
    MS[$engine,$t,$row]+="$ms "
    VAL[$engine,$t,$row]+="$value "
    UNIT[$row]=$unit
    printf '  %-16s threads %-2s %-6s %9s ms  %9s %s  (%s frames)\n' \
        "$row" "$t" "$engine" "$ms" "$value" "$unit" "$frames" >&2
}

# The median of the words of $1 (the mean of the middle two for an even count).
median() {
    printf '%s\n' $1 | sort -g |
        awk '{ a[NR] = $1 } END { print NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'
}

# The throughput at the median time: a row's work (pixels or triangles per
# frame) is fixed, so value * ms is the same in every run.
value_at() { awk -v v="${1%% *}" -v m="${2%% *}" -v med="$3" 'BEGIN { print v * m / med }'; }

for ((round = 1; round <= ROUNDS; round++)); do
    echo "round $round/$ROUNDS" >&2
    for t in $THREADS; do
        for row in "${ROW_LIST[@]}"; do
            [[ -z ${PARVO_ONLY[$row]:-} ]] && run mesa "$t" "$row"
            run parvo "$t" "$row"
        done
    done
done

fmt() { awk -v v="$1" -v ms="$2" -v u="$3" 'BEGIN { printf "%.1f %s (%.2f ms)", v, u, ms }'; }

TABLE=$(
    echo "## parvo vs Mesa llvmpipe"
    echo
    header | sed 's/^/- /'
    echo "- $ROUNDS rounds, each run at most $FRAMES frames / $BUDGET s; medians over the rounds of each run's median frame"
    echo
    echo "| row | threads | llvmpipe | parvo | parvo/llvmpipe |"
    echo "|---|---|---|---|---|"
    for row in "${ROW_LIST[@]}"; do
        for t in $THREADS; do
            pms=$(median "${MS[parvo,$t,$row]}")
            pv=$(value_at "${VAL[parvo,$t,$row]}" "${MS[parvo,$t,$row]}" "$pms")
            pcell=$(fmt "$pv" "$pms" "${UNIT[$row]}")
            if [[ -n ${PARVO_ONLY[$row]:-} ]]; then
                tri=${MS[parvo,$t,plane-trilinear]:-}
                if [[ -n $tri ]]; then
                    ratio=$(awk -v a="$pms" -v b="$(median "$tri")" 'BEGIN { printf "EWA time / parvo trilinear time = %.2f", a / b }')
                else
                    ratio="(run plane-trilinear too for the EWA/trilinear ratio)"
                fi
                echo "| $row | $t | — | $pcell | $ratio |"
            else
                mms=$(median "${MS[mesa,$t,$row]}")
                mv=$(value_at "${VAL[mesa,$t,$row]}" "${MS[mesa,$t,$row]}" "$mms")
                ratio=$(awk -v a="$pv" -v b="$mv" 'BEGIN { printf "%.2f", a / b }')
                echo "| $row | $t | $(fmt "$mv" "$mms" "${UNIT[$row]}") | $pcell | $ratio |"
            fi
        done
    done
    echo
    echo "parvo/llvmpipe is the ratio of throughputs: > 1 means parvo is faster."
)
echo "$TABLE"
out=$BUILD/vs-mesa-$(date '+%Y%m%d-%H%M%S').md
echo "$TABLE" >"$out"
echo "(table saved as $out)" >&2
