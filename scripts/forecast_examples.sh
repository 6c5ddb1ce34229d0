#!/usr/bin/env bash
# The operability-forecast examples (docs/forecast.md, "Examples"), as a command sequence:
#   1. dsv-80 at the NORA3 point in the southern North Sea: its response table, a 48 h
#      "forecast" cut from the NORA3 2000 hindcast (a hindcast, not a forecast: what the
#      weather was, used as if it had been forecast), the lift of operations/forecast-lift.toml,
#      and the hindcast replayed as forecasts with and without a forecast error;
#   2. the 294 m container ship at its 15.2 m quay (berths/container-nylon.toml) judged by the
#      Sea21 criteria and its lines, the same hindcast refracted and shoaled from the NORA3 point
#      to the quay, with the bound long wave there.
# Needs the build (scripts/build.sh) and ../shared/data. Outputs: reports/out/forecast-dsv80/
# and reports/out/forecast-berth/ (or the folder given), each with table/, forecast/ and check/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
W="$root/build/workability"
nora3="$root/../shared/data/metocean/NORA3_wind_wave_lon1.32_lat53.324_20000101_20001231.csv"
if [ ! -f "$nora3" ]; then echo "forecast examples: $nora3 (the team's reference data) is absent" >&2; exit 1; fi
out="${1:-$root/reports/out}"
cols=(--hs-column hs --tp-column tp --direction-column thq --wind-column wind_speed_10m --wind-direction-column wind_direction_10m)

d="$out/forecast-dsv80"
mkdir -p "$d"
"$W" response-table --vessel "$root/vessels/dsv-80" --criteria "$root/criteria/marin-dsv.toml" \
  --headings 0:15:180 --tp 2:1:20 --hs 0.5:0.5:8 --out "$d/table"
"$W" forecast --forecast "$nora3" "${cols[@]}" --start "2000-04-05 12:00" --hours 48 --table "$d/table" \
  --vessel "$root/vessels/dsv-80" --criteria "$root/criteria/marin-dsv.toml" --vessel-heading-deg 30 \
  --alpha-table "$root/operations/alpha-illustrative.csv" --operation "$root/operations/forecast-lift.toml" --out "$d/forecast"
checked=(--vessel "$root/vessels/dsv-80" --criteria "$root/criteria/marin-dsv.toml")
"$W" forecast-check --series "$nora3" "${cols[@]}" --table "$d/table" "${checked[@]}" --vessel-heading-deg 30 --t-pop-h 8 \
  --alphas 0.6,0.7,0.8,0.9,1 --out "$d/check-perfect"
"$W" forecast-check --series "$nora3" "${cols[@]}" --table "$d/table" "${checked[@]}" --vessel-heading-deg 30 --t-pop-h 8 \
  --alphas 0.6,0.7,0.8,0.9,1 --error-sigma-0 0.08 --error-sigma-per-day 0.1 --realisations 50 --out "$d/check-error"
echo "dsv-80 forecast written to $d/forecast (forecast_operability.csv, forecast_windows.csv, forecast_timeline.svg)"

b="$out/forecast-berth"
mkdir -p "$b"
"$W" response-table --vessel "$root/vessels/container-294" --berth "$root/berths/container-nylon.toml" \
  --criteria "$root/criteria/sea21-container-lines.toml" --headings 120,150,180 --tz 3:1:10 --hs 0.5:0.5:3 --check-points 2 \
  --out "$b/table"
"$W" forecast --forecast "$nora3" "${cols[@]}" --start "2000-10-11 00:00" --hours 48 --table "$b/table" \
  --vessel "$root/vessels/container-294" --berth "$root/berths/container-nylon.toml" \
  --criteria "$root/criteria/sea21-container-lines.toml" --site-depth 15.2 --offshore-depth 35 --shoreward-deg 225 --vessel-heading-deg 15 --out "$b/forecast"
echo "berthed-ship forecast written to $b/forecast"
