#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ (clang, ASan + UBSan) into build-fuzz/, assembles each
# target's seed corpus from the shipped files (climates/, vessels/, criteria/, reports/, the
# stored crashers in tests/hostile/fuzz-crashers/) and from ../shared/data when it is present,
# then runs the targets one after the other (fuzz/README.md).
#
#   scripts/fuzz.sh [--seconds N] [--replay] [TARGET...]
#
#   --seconds N  fuzzing time per target (default: $WORKABILITY_FUZZ_SECONDS, else 60)
#   --replay     no fuzzing: run every corpus input and every stored crasher once (-runs=0),
#                a cheap regression check for CI; fails if any of them is a finding
#   TARGET       e.g. fuzz_wamit_3 or wamit_3 (default: all, see build-fuzz/fuzz-targets.txt)
#
# Per target it prints executions, corpus size and findings; the inputs of findings go to
# build-fuzz/findings/<target>/. Exit status 1 when any target had a finding.
# Environment: WORKABILITY_FUZZ_BUILD_DIR (default build-fuzz), WORKABILITY_FUZZ_JOBS (build
# jobs, default 2), WORKABILITY_FUZZ_NO_BUILD=1 to use the build as it is.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${WORKABILITY_FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${WORKABILITY_FUZZ_SECONDS:-60}"
replay=0
targets=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --seconds=*) seconds="${1#*=}"; shift ;;
    --replay) replay=1; shift ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) targets+=("fuzz_${1#fuzz_}"); shift ;;
  esac
done

if [[ "${WORKABILITY_FUZZ_NO_BUILD:-0}" != 1 ]]; then
  CXX="${CXX:-clang++-14}" CC="${CC:-clang-14}" cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DWORKABILITY_FUZZ=ON -DWORKABILITY_SANITIZE=ON -DWORKABILITY_BUILD_TESTS=OFF -DWORKABILITY_BUILD_BENCH=OFF >/dev/null
  if [[ ${#targets[@]} -eq 0 ]]; then mapfile -t build_targets < "$build/fuzz-targets.txt"; else build_targets=("${targets[@]}"); fi
  cmake --build "$build" -j "${WORKABILITY_FUZZ_JOBS:-2}" --target "${build_targets[@]}"
fi
[[ ${#targets[@]} -gt 0 ]] || mapfile -t targets < "$build/fuzz-targets.txt"

shared="$root/../shared/data"
seeds="$build/seeds"      # rebuilt on every run from the files above
corpus="$build/corpus"    # what fuzzing found interesting; kept between runs
findings="$build/findings"
crashers="$root/tests/hostile/fuzz-crashers"

# Large files are cut to their first lines: a seed of a few kilobytes mutates far faster, and the
# readers' paths are all reached within the first lines.
seed() {  # seed TARGET FILE [NAME]
  local dir="$seeds/$1" file="$2" name="${3:-$(echo "${2#"$root"/}" | tr '/' '_')}"
  [[ -f "$file" ]] || return 0
  mkdir -p "$dir"
  if [[ $(stat -c %s "$file") -gt 32768 && "$file" != *.nc ]]; then head -n 200 "$file" > "$dir/$name"; else cp "$file" "$dir/$name"; fi
}
seed_text() {  # seed_text TARGET NAME TEXT
  mkdir -p "$seeds/$1"
  printf '%s' "$3" > "$seeds/$1/$2"
}
sep=$'\n====\n'
# A multi-file seed: the parts joined by the separator of fuzz/fuzz_support.hpp (a missing
# file is an empty part).
seed_parts() {  # seed_parts TARGET NAME FILE...
  local target="$1" name="$2" text="" first=1 f
  shift 2
  for f in "$@"; do
    [[ $first == 1 ]] || text+="$sep"
    first=0
    if [[ -f "$f" ]]; then
      if [[ $(stat -c %s "$f") -gt 32768 ]]; then text+="$(head -n 200 "$f")"; else text+="$(cat "$f")"; fi
    fi
  done
  seed_text "$target" "$name" "$text"
}

assemble_seeds() {
  rm -rf "$seeds"
  mkdir -p "$seeds"
  local c f d
  for c in "$root"/climates/*/; do
    c="${c%/}"
    seed_parts fuzz_climate_folder "$(basename "$c")" "$c/climate.toml" "$c/states.csv" "$c/transition_matrix.csv" \
      "$c/monthly_transition_matrices.csv" "$c/persistence.csv" "$c/scatter.csv"
    seed fuzz_transition_matrix "$c/transition_matrix.csv"
    seed fuzz_transition_matrix "$c/monthly_transition_matrices.csv"
    seed fuzz_states "$c/states.csv"
    seed fuzz_scatter "$c/scatter.csv"
  done
  for f in "$root"/vessels/*/vessel.toml; do seed fuzz_vessel_toml "$f"; done
  for f in "$root"/vessels/*/sections.csv; do seed fuzz_hull_sections "$f"; done
  for f in "$root"/criteria/*.toml; do seed fuzz_criteria "$f"; done
  for f in "$root"/reports/*.toml; do seed fuzz_study "$f"; done
  for f in "$root"/operations/*.toml; do seed fuzz_operation "$f"; done
  # Formats with no shipped file: small examples from docs/formats/.
  seed_text fuzz_series_csv example.csv $'#NORA3_wave_sub DATA\ntime,hs,tm2,tp,wind_speed_10m\n2000-01-01 00:00:00,0.79,2.86,3.91,5.1\n2000-01-01 01:00:00,0.81,2.90,4.02,5.3\n2000-01-01 03:00:00,,2.95,4.10,NA\n'
  seed_text fuzz_ndbc example.dat $'#YY  MM DD hh mm WDIR WSPD GST  WVHT   DPD   APD MWD   PRES  ATMP  WTMP  DEWP  VIS  TIDE\n#yr  mo dy hr mn degT m/s  m/s     m   sec   sec degT   hPa  degC  degC  degC   mi    ft\n2012 01 01 00 50 296  5.5  6.3  0.89  5.56  4.60 999 1007.8 999.0 999.0 999.0 99.0 99.00\n2012 01 01 01 50 300  5.8  6.9  0.93  5.88  4.71 290 1008.1 999.0 999.0 999.0 99.0 99.00\n'
  seed_text fuzz_series_manifest example.toml $'file = "buoy.dat"\nformat = "ndbc"\ntime_step_h = 1\nhs_column = "WVHT"\ntz_column = "APD"\ntp_column = "none"\n'
  seed_text fuzz_capytaine_dataset empty ""
  seed_parts fuzz_response_table small "$root/tests/forecast/data/small_table/manifest.toml" "$root/tests/forecast/data/small_table/response_table.csv"
  seed fuzz_alpha_table "$root/operations/alpha-illustrative.csv"
  seed_text fuzz_harbour_table example.csv $'# amplification at the berth\nperiod_s,direction_deg,amplification\n4,180,0.3\n4,240,0.5\n12,180,0.6\n12,240,0.9\n'
  seed_text fuzz_state_series example.csv $'time_utc,state\n2000-01-01 00:00,1\n2000-01-01 03:00,2\n2000-01-01 09:00,8\n'
  seed_text fuzz_rao_csv example.csv "$(printf '%s\n' '# RAOs' 'period_s,omega_rad_s,heading_deg,dof,amplitude,phase_deg'
    for dof in surge sway heave roll pitch yaw; do for h in 90 180; do
      echo "10,0.6283185307,$h,$dof,1,0"; echo "5,1.256637061,$h,$dof,0.5,-45"; done; done)"
  if [[ -d "$shared" ]]; then
    for f in "$shared"/metocean/*scatter*.csv; do
      seed fuzz_scatter "$f" "shared_$(basename "$f")"
      printf 'name = "shared"\n[scatter]\nfile = "scatter.csv"\nhs_labels = "class-centre"\n' > "$seeds/scatter-climate.toml"
      seed_parts fuzz_climate_folder "shared_$(basename "$f")" "$seeds/scatter-climate.toml" - - - - "$f"
    done
    for f in "$shared"/metocean/*.csv; do [[ "$f" == *scatter* ]] || seed fuzz_series_csv "$f" "shared_$(basename "$f")"; done
    for f in "$shared"/metocean/*.dat; do seed fuzz_ndbc "$f" "shared_$(basename "$f")"; done
    for d in "$shared"/hydro/wamit-*/; do
      d="${d%/}"
      local p="$d/$(basename "$(ls "$d"/*.1 | head -n 1)" .1)" n="shared_$(basename "$d")"
      seed fuzz_wamit_1 "$p.1" "$n.1"
      seed fuzz_wamit_3 "$p.3" "$n.3"
      seed fuzz_wamit_4 "$p.4" "$n.4"
      seed fuzz_wamit_9 "$p.9" "$n.9"
      seed fuzz_wamit_hst "$p.hst" "$n.hst"
      seed fuzz_wamit_frc "$p.frc" "$n.frc"
      seed_parts fuzz_wamit_out "$n" "$p.out" "$p.cfg" "$p.gdf" "$p.pot"
    done
    for f in "$shared"/hydro/capytaine-*/*.nc; do seed fuzz_capytaine "$f" "shared_$(basename "$f")"; done
  fi
  # The stored crashers: every fix stays fixed.
  for d in "$crashers"/*/; do
    [[ -d "$d" ]] || continue
    for f in "$d"*; do seed "fuzz_$(basename "$d")" "$f" "crasher_$(basename "$f")"; done
  done
}

assemble_seeds
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
status=0
printf '%-26s %12s %8s %8s %8s %s\n' target executions seconds corpus findings "" | tee "$build/fuzz-summary.txt"
for t in "${targets[@]}"; do
  bin="$build/fuzz/$t"
  [[ -x "$bin" ]] || { echo "fuzz.sh: $bin is not built" >&2; exit 2; }
  mkdir -p "$corpus/$t" "$findings/$t" "$seeds/$t"
  log="$build/logs/$t.log"
  mkdir -p "$(dirname "$log")"
  before=$(find "$findings/$t" -type f | wc -l)
  started=$SECONDS
  stored="$crashers/${t#fuzz_}"
  dirs=("$corpus/$t" "$seeds/$t")
  [[ -d "$stored" ]] && dirs+=("$stored")
  # The inputs are run from the build's temporary folder so that a run never writes beside
  # the sources (libFuzzer writes artifacts only where -artifact_prefix says).
  if [[ $replay == 1 ]]; then
    args=(-runs=0)
  else
    args=(-max_total_time="$seconds" -print_final_stats=1)
  fi
  set +e
  (cd "$build" && "$bin" "${args[@]}" -rss_limit_mb=2048 -timeout=10 -artifact_prefix="$findings/$t/" "${dirs[@]}") > "$log" 2>&1
  rc=$?
  set -e
  after=$(find "$findings/$t" -type f | wc -l)
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)
  [[ -n "$execs" ]] || execs=$(grep -o '#[0-9]*' "$log" | tail -n 1 | tr -d '#' || true)
  # libFuzzer's own count of the corpus it holds (seeds and stored crashers included).
  units=$(grep -o 'corp: [0-9]*' "$log" | tail -n 1 | grep -o '[0-9]*$' || true)
  [[ -n "$units" ]] || units=$(find "${dirs[@]}" -type f | wc -l)
  found=$((after - before))
  [[ $rc -eq 0 || $found -gt 0 ]] || found=1  # a failure that left no artifact (e.g. a crash while loading)
  note=""
  if [[ $found -gt 0 ]]; then
    status=1
    note="$(grep -m 1 -E 'ERROR: (AddressSanitizer|libFuzzer|LeakSanitizer)|runtime error|FINDING' "$log" | cut -c 1-120) (see $log)"
  fi
  printf '%-26s %12s %8s %8s %8s %s\n' "$t" "${execs:-?}" "$((SECONDS - started))" "$units" "$found" "$note" | tee -a "$build/fuzz-summary.txt"
done
exit $status
