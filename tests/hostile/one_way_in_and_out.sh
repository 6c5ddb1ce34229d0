#!/usr/bin/env bash
# Keeps the file-handling faults from coming back: every input file is read through
# core/text_file (folders, missing and oversized files, byte-order marks: one set of checks) and
# every output goes through core/output_folder (one staged commit, no partial output). This
# fails when code under src/ opens a file any other way. Allowed besides those two: the netCDF
# reader (the library opens the file, after require_input_file) and write_wamit, which writes
# a database to a prefix the caller chooses (tests and the WAMIT round trip).
# usage: one_way_in_and_out.sh REPOSITORY
set -u
cd "$1/src" || exit 1
found=$(grep -rnE 'std::(i|o)?fstream|fopen\(|std::filesystem::rename|fs::rename|nc_open\(' --include='*.cpp' --include='*.hpp' . |
  grep -vE '^\./core/(text_file|output_folder)\.cpp:' |
  grep -vE '^\./hydro/io/capytaine\.cpp:.*nc_open\(' |
  grep -vE '^\./hydro/io/wamit\.cpp:.*std::ofstream out\(path')
if [ -n "$found" ]; then
  echo "files opened outside core/text_file and core/output_folder:"
  echo "$found"
  exit 1
fi
grep -q 'require_input_file' hydro/io/capytaine.cpp || { echo "capytaine.cpp: nc_open without require_input_file"; exit 1; }
echo "ok: every input through core/text_file, every output through core/output_folder"
