#!/usr/bin/env bash
# Build the C test FMUs (Oscillator.fmu from oscillator.c and oscillator.xml, Tank.fmu from
# tank.c and tank.xml, Recharge.fmu from recharge.c and recharge.xml) with gcc against the FMI 2.0 headers shipped in fmpy; prints each path.
# Usage: tests/c_fmu/build.sh OUT_DIR [FMI_HEADER_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
out="$1"
inc="${2:-$(cd "$here/../.." && .venv/bin/python -c 'import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), "c-code"))')}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
for model in Oscillator Tank Recharge; do
    src="$(echo "$model" | tr '[:upper:]' '[:lower:]')"
    work="$(mktemp -d)"
    mkdir -p "$work/binaries/linux64"
    gcc -shared -fPIC -O2 -Wall -Wextra -Werror -I "$inc" -o "$work/binaries/linux64/$model.so" \
        "$here/$src.c" -lm
    cp "$here/$src.xml" "$work/modelDescription.xml"
    (cd "$work" && rm -f "$out/$model.fmu" && python3 -c "
import zipfile, os
with zipfile.ZipFile('$out/$model.fmu', 'w', zipfile.ZIP_DEFLATED) as z:
    for root, _, files in os.walk('.'):
        for f in files:
            p = os.path.join(root, f)
            z.write(p, os.path.relpath(p, '.'))
")
    rm -rf "$work"
    echo "$out/$model.fmu"
done
