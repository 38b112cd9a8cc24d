#!/usr/bin/env bash
# Build the C test FMUs with gcc against the FMI headers in tests/c_fmu/fmi2 and fmi3 (the
# Modelica Association's, BSD, with their licence): Oscillator.fmu, Tank.fmu, Recharge.fmu and Stiff.fmu
# (FMI 2.0, from <model>.c and <model>.xml) and Types3.fmu (FMI 3.0, from types3.c and
# types3.xml); prints each path. Needs nothing but gcc and Python 3 (for the zip).
# Usage: tests/c_fmu/build.sh OUT_DIR
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
out="${1:?usage: tests/c_fmu/build.sh OUT_DIR}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
fmi2_platform=linux64
fmi3_platform="$(uname -m)-linux"
# TankStateless and TankFlagged: tank.c without its FMU-state and derivative functions
# (-DTANK_STATELESS); the first declares no such capability, the second still declares
# canGetAndSetFMUstate="true" (a description and binary that disagree).
for model in Oscillator Tank Recharge Types3 TankStateless TankFlagged Stiff; do
    src="$(echo "$model" | tr '[:upper:]' '[:lower:]')"
    defines=()
    if [ "$model" = Types3 ]; then
        inc="$here/fmi3"; platform="$fmi3_platform"
    else
        inc="$here/fmi2"; platform="$fmi2_platform"
    fi
    case "$model" in TankStateless | TankFlagged) src=tank; defines=(-DTANK_STATELESS) ;; esac
    work="$(mktemp -d)"
    mkdir -p "$work/binaries/$platform"
    gcc -shared -fPIC -O2 -Wall -Wextra -Werror "${defines[@]}" -I "$inc" \
        -o "$work/binaries/$platform/$model.so" "$here/$src.c" -lm
    case "$model" in
    TankStateless)
        sed -e 's/modelName="Tank"/modelName="TankStateless"/' -e 's/modelIdentifier="Tank"/modelIdentifier="TankStateless"/g' \
            -e 's/ canGetAndSetFMUstate="true"//g' "$here/tank.xml" > "$work/modelDescription.xml" ;;
    TankFlagged)
        sed -e 's/modelName="Tank"/modelName="TankFlagged"/' -e 's/modelIdentifier="Tank"/modelIdentifier="TankFlagged"/g' \
            "$here/tank.xml" > "$work/modelDescription.xml" ;;
    *) cp "$here/$src.xml" "$work/modelDescription.xml" ;;
    esac
    # Zipped beside the target and renamed into place: a test reading the FMU while another
    # (a parallel pytest worker) rebuilds it sees the old file or the new one, whole.
    part="$out/.$model.fmu.$$"
    (cd "$work" && python3 -c "
import zipfile, os
with zipfile.ZipFile('$part', 'w', zipfile.ZIP_DEFLATED) as z:
    for root, _, files in os.walk('.'):
        for f in files:
            p = os.path.join(root, f)
            z.write(p, os.path.relpath(p, '.'))
")
    mv -f "$part" "$out/$model.fmu"
    rm -rf "$work"
    echo "$out/$model.fmu"
done
