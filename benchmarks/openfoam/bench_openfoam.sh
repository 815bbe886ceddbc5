#!/usr/bin/env bash
# OpenFOAM v1912 twoPhaseEulerFoam peer run of the ktgf 2D bubbling bed (issue 5, scene 6).
# Benchmark peer only, never a dependency of ktgf. Takes the RAS/fluidisedBed tutorial (the one with
# kinetic theory: Gidaspow-Ergun-Wen-Yu drag, Lun pressure, Gidaspow viscosity and conductivity,
# Sinclair-Jackson g0 with alphaMax 0.62, Johnson-Jackson friction above 0.5), makes the gas laminar
# and the case isothermal at 300 K, runs it on one core for END_TIME seconds and writes
# OUT/openfoam_summary.json (wall and CPU time, steps, cells, cell-steps/s, pressure-drop and
# bed-height statistics) via postprocess.py.
#   usage: benchmarks/openfoam/bench_openfoam.sh [END_TIME=2] [OUT=reports/openfoam]
#   env: KTGF_OF_STARTUP (s discarded, default 0.5), KTGF_OF_KEEP=DIR keeps the case there (to rerun
#   postprocess.py on it), KTGF_OF_CASE=DIR postprocesses an existing case instead of running OpenFOAM,
#   KTGF_OF_GAS=constant_density replaces the tutorial's perfect-gas air by air of constant density
#   1.16 kg/m^3 (ktgf's incompressible gas), to isolate the gas compressibility in the comparison.
set -euo pipefail
END_TIME=${1:-2}
OUT=$(realpath -m "${2:-reports/openfoam}")
HERE=$(cd "$(dirname "$0")" && pwd)
TUT=/usr/share/doc/openfoam-examples/examples/multiphase/twoPhaseEulerFoam/RAS/fluidisedBed
if ! command -v twoPhaseEulerFoam >/dev/null || [ ! -d "$TUT" ]; then
  if [ "$(id -u)" = 0 ]; then
    apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y openfoam openfoam-examples
  else
    echo "needs Debian packages openfoam openfoam-examples (run as root to install)" >&2; exit 2
  fi
fi
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}  # Debian package: no bashrc needed
if [ -n "${KTGF_OF_CASE:-}" ]; then
  mkdir -p "$OUT"
  KTGF_OF_STARTUP=${KTGF_OF_STARTUP:-0.5} python3 "$HERE/postprocess.py" "$KTGF_OF_CASE" "$END_TIME" "$OUT/openfoam_summary.json"
  echo "wrote $OUT/openfoam_summary.json"; exit 0
fi
CASE=$(mktemp -d /tmp/ktgf_of_XXXXXX)
trap 'if [ -n "${KTGF_OF_KEEP:-}" ]; then rm -rf "$KTGF_OF_KEEP"; mv "$CASE" "$KTGF_OF_KEEP"; else rm -rf "$CASE"; fi' EXIT
cp -r "$TUT"/. "$CASE"/
cd "$CASE"
for f in 0/*.gz; do gunzip -f "$f"; done
# Laminar gas (the issue's configuration); particles keep the kineticTheory model.
sed -i 's/^simulationType *RAS;/simulationType  laminar;/' constant/turbulenceProperties.air
# Isothermal at 300 K: both phases start at the inlet temperature.
sed -i 's/^internalField .*uniform 600;/internalField       uniform 300;/' 0/T.air
sed -i 's/^internalField .*uniform [0-9.e+-]*;/internalField       uniform 300;/' 0/T.particles
# Run length; write only the end state; pressure at inlet and outlet every step.
sed -i "s/^endTime .*/endTime         $END_TIME;/; s/^writeInterval .*/writeInterval   $END_TIME;/" system/controlDict
python3 "$HERE/add_probes.py" system/controlDict
case "${KTGF_OF_GAS:-perfect_gas}" in
  perfect_gas) ;;
  constant_density)
    sed -i 's/^\( *equationOfState\) *perfectGas;/\1 rhoConst;/' constant/thermophysicalProperties.air
    sed -i 's/^\( *\)thermodynamics$/\1equationOfState\n\1{\n\1    rho         1.16;\n\1}\n\1thermodynamics/' \
      constant/thermophysicalProperties.air
    grep -q 'rhoConst' constant/thermophysicalProperties.air ;;
  *) echo "KTGF_OF_GAS must be perfect_gas or constant_density, got '${KTGF_OF_GAS}'" >&2; exit 2 ;;
esac
blockMesh > log.blockMesh 2>&1
setFields > log.setFields 2>&1
/usr/bin/time -f '%e %U %S' -o time.txt twoPhaseEulerFoam > log.solver 2>&1
mkdir -p "$OUT"
cp log.solver "$OUT/log.twoPhaseEulerFoam"
KTGF_OF_STARTUP=${KTGF_OF_STARTUP:-0.5} python3 "$HERE/postprocess.py" "$CASE" "$END_TIME" "$OUT/openfoam_summary.json"
echo "wrote $OUT/openfoam_summary.json"
