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
