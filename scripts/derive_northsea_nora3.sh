#!/usr/bin/env bash
# Regenerates climates/northsea-nora3-2000/ from the team's NORA3 record in ../shared/data
# (docs/formats/climate.md, "Shipped climates"). Only the derived tables are written
# (--no-series): the record itself stays in ../shared and is never copied into the repository.
# tests/climate/shipped_climate_test.cpp runs the same derivation and compares every table with
# the shipped folder, so change the options here and there together.
# Usage: scripts/derive_northsea_nora3.sh [path/to/workability] (default build/workability)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exe="$(realpath "${1:-$root/build/workability}")"
cd "$root"  # the input path below is relative to the repository root, as climate.toml records it
args=(--input ../shared/data/metocean/NORA3_wind_wave_lon1.32_lat53.324_20000101_20001231.csv
      --hs-column hs --tz-column tm2 --tp-column tp
      --dt 2h --resample block-mean
      --classes 0,0.5,1,1.5,2,2.5,3,3.5,4
      --chain full --monthly
      --scatter-period tz
      --scatter-hs-classes 0,0.5,1,1.5,2,2.5,3,3.5,4,5
      --scatter-period-classes 1,2,3,4,5,6,7,8,9,10
      --no-series
      --name northsea-nora3-2000
      --out climates/northsea-nora3-2000)
note="NORA3 wave and wind hindcast, MET Norway (attribution: data from MET Norway's NORA3 hindcast); \
site: southern North Sea, NORA3 wave point 53.3249 N 1.3358 E, about 45 km off Norfolk; \
period: 2000-01-01 00:00 to 2000-12-31 23:00 UTC, 8784 hourly records, no gaps; \
source file: NORA3_wind_wave_lon1.32_lat53.324_20000101_20001231.csv (team reference data, ../shared/data/README.md); \
Tz is the file's tm2 (Tm02); units: Hs and class limits m, Tz and tz_s s, time_step_h h; \
one year only: monthly rows seen fewer than 30 times or left fewer than 5 times take the all-months row (notes.txt); \
command (scripts/derive_northsea_nora3.sh, from the repository root): workability climate-from-series ${args[*]} --source-note <this text>"
"$exe" climate-from-series "${args[@]}" --source-note "$note"
