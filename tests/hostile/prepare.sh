# Helpers for the prepare step of a hostile case (sourced by run_case.sh; ROOT is the repository).
# Each copies shipped data into the case's scratch folder and breaks one thing in it.

# climate_copy DIR [SITE]: a copy of a shipped climate folder (default: the MARIN North Sea chain).
climate_copy() { cp -r "$ROOT/climates/${2:-northsea-marin1986}" "$1"; }

# vessel_copy DIR [VESSEL]: a copy of a shipped vessel folder (default dsv-80).
vessel_copy() { cp -r "$ROOT/vessels/${2:-dsv-80}" "$1"; }

# study_copy FILE [STUDY]: a shipped study with its ../ paths made absolute, so it runs from here.
study_copy() { sed "s#\"\\.\\./#\"$ROOT/#g" "$ROOT/reports/${2:-default}.toml" > "$1"; }

# set_key FILE KEY VALUE: the first line "KEY = ..." becomes "KEY = VALUE" (fails if absent).
set_key() {
  grep -qE "^$2 *=" "$1" || { echo "set_key: no key $2 in $1"; return 1; }
  sed -i -E "0,/^$2 *=.*/s##$2 = $3#" "$1"
}

# add_after FILE LINE_PATTERN TEXT: inserts TEXT after the first line matching LINE_PATTERN.
add_after() {
  grep -qE "$2" "$1" || { echo "add_after: no line $2 in $1"; return 1; }
  sed -i -E "0,/$2/s##&\n$3#" "$1"
}

# forecast_inputs: a small response table of dsv-80 (table/, on dsv-80's motion criteria:
# 90 and 180 deg, Tz 6 and 8 s, Hs 1 and 2 m) and a 4 h forecast f.csv in head seas for a vessel heading north.
forecast_inputs() {
  "$W" -q response-table --vessel "$ROOT/vessels/dsv-80" --criteria "$ROOT/criteria/marin-dsv-motions.toml" --headings 90,180 \
    --tz 6,8 --hs 1,2 --check-points 0 --out table || return 1
  printf 'time,hs_m,tp_s,wave_from_deg\n2000-01-01 00:00,1.0,9,0\n2000-01-01 01:00,1.5,9,0\n2000-01-01 02:00,1.2,9,0\n2000-01-01 03:00,1.1,9,0\n' > f.csv
}
