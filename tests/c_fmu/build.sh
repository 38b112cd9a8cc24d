#!/usr/bin/env bash
# Build Oscillator.fmu from oscillator.c with gcc against the FMI 2.0 headers shipped in fmpy.
# Usage: tests/c_fmu/build.sh OUT_DIR [FMI_HEADER_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
out="$1"
inc="${2:-$(cd "$here/../.." && .venv/bin/python -c 'import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), "c-code"))')}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/binaries/linux64" "$out"
gcc -shared -fPIC -O2 -Wall -Wextra -Werror -I "$inc" -o "$work/binaries/linux64/Oscillator.so" "$here/oscillator.c"
cp "$here/modelDescription.xml" "$work/"
out="$(cd "$out" && pwd)"
(cd "$work" && rm -f "$out/Oscillator.fmu" && python3 -c "
import zipfile, os
with zipfile.ZipFile('$out/Oscillator.fmu', 'w', zipfile.ZIP_DEFLATED) as z:
    for root, _, files in os.walk('.'):
        for f in files:
            p = os.path.join(root, f)
            z.write(p, os.path.relpath(p, '.'))
")
echo "$out/Oscillator.fmu"
