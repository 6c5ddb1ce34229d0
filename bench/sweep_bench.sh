#!/usr/bin/env bash
# The sweep at scale (docs/sweep.md, "Speed"): 100 sites x 2 vessels x 12 start months x 8
# headings of a 240 h job, with its wall time and peak memory. The sites are SYNTHETIC: the
# shared NORA3 2000 (southern North Sea) and ERA5 2000-2010 (South China Sea) series with their
# Hs scaled by 0.80, 0.82, ..., 1.78 (50 factors each, periods unchanged), each made a climate by
# climate-from-series. They exist to load the engine, not to describe any real site.
# Usage: bash bench/sweep_bench.sh [BUILD] (default build/); needs ../shared/data. Scratch files
# go to a temporary folder, removed at the end.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
W="$(realpath "${1:-$root/build}")/workability"
shared="$root/../shared/data/metocean"
nora3="$shared/NORA3_wind_wave_lon1.32_lat53.324_20000101_20001231.csv"
era5="$shared/ERA5_lon109.94_lat15.51_20000101_20101231.csv"
for f in "$nora3" "$era5"; do [ -f "$f" ] || { echo "sweep bench: $f (the team's reference data) is absent" >&2; exit 1; }; done
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# scaled SERIES FACTOR HS_COLUMN OUT: the series with its Hs column multiplied by FACTOR.
scaled() {
  awk -F, -v OFS=, -v f="$2" -v col="$3" '
    /^#/ { print; next }
    !header { for (i = 1; i <= NF; i++) if ($i == col) c = i; header = 1; print; next }
    { if ($c != "") $c = sprintf("%.3f", $c * f); print }' "$1" > "$4"
}

echo "sweep bench: 100 synthetic climates ..." >&2
sites=""
for k in $(seq 0 49); do
  f=$(awk -v k="$k" 'BEGIN { printf "%.2f", 0.80 + 0.02 * k }')
  scaled "$nora3" "$f" hs "$tmp/nora3-$f.csv"
  "$W" -q climate-from-series --input "$tmp/nora3-$f.csv" --hs-column hs --tz-column tm2 --tp-column tp --dt 2h \
    --classes 0,0.5,1,1.5,2,2.5,3,3.5,4,5,6 --monthly --no-series --name "synthetic-nora3-x$f" --out "$tmp/sites/synthetic-nora3-x$f"
  scaled "$era5" "$f" swh "$tmp/era5-$f.csv"
  "$W" -q climate-from-series --input "$tmp/era5-$f.csv" --hs-column swh --tz-column none --tp-column pp1d --dt 3h \
    --classes 0,0.5,1,1.5,2,2.5,3,3.5,4,5,6 --monthly --no-series --name "synthetic-era5-x$f" --out "$tmp/sites/synthetic-era5-x$f"
done

cat > "$tmp/study.toml" <<TOML
name = "sweep-bench"
criteria = "$root/criteria/marin-dsv.toml"
headings_deg = [180, 157.5, 135, 112.5, 90, 67.5, 45, 22.5]
[spectrum]
shape = "pierson-moskowitz"
[[vessel]]
name = "dsv-80"
folder = "$root/vessels/dsv-80"
[[vessel]]
name = "dsv-110"
folder = "$root/vessels/dsv-110"
[job]
climate = "$tmp/sites/synthetic-nora3-x1.00"
hours = 240
penalty = "restart-delay:24"
method = "exact"
start_month = "all"
TOML
printf 'name = "sweep-bench"\nstudy = "%s/study.toml"\nsites_folder = "%s/sites"\n' "$tmp" "$tmp" > "$tmp/sweep.toml"

echo "sweep bench: 100 sites x 2 vessels x 12 months x 8 headings ..." >&2
status=0
/usr/bin/time -f "sweep bench: wall %e s, peak memory %M kB, on $(nproc) cores" "$W" -q sweep "$tmp/sweep.toml" --out "$tmp/out" || status=$?
echo "sweep bench: exit status $status; $(($(wc -l < "$tmp/out/sweep_results.csv") - 1)) rows, $(($(wc -l < "$tmp/out/sweep_errors.csv") - 1)) failed sites" >&2
