#!/bin/bash
# The freerun identify fits of results/suboff-captive (run from this folder: bash fit/run_fits.sh [freerun] [CONFIG]).
# CONFIG empty: the bare hull (records/medium, records/arm, records/pmm -> fit/); sail-wf or planes-wf: the
# appended configuration (records/CONFIG/{medium,arm,pmm} -> fit/CONFIG/).
# Prime form on the vehicle's L = L_OA = 4.356 m; make_summary.py converts to L_BP = 4.261 m.
set -e
FR=${1:-freerun}
CFG=${2:-}
cd "$(dirname "$0")/.."
if [ -n "$CFG" ]; then RR=records/$CFG; FD=fit/$CFG; mkdir -p $FD; else RR=records; FD=fit; fi
V=../../cases/suboff/vehicle.json
# terms no static drift / arm / PMM sway-yaw record of the bare hull excites, and the offsets Y*, Z*, K*, M*, N*
# (zero for a body of revolution: the beta = 0 record gives |Y'|, |N'| < 1e-8)
NOT="Xudot Ypdot Yp Kpdot Kp Npdot Np Zqdot Mqdot Zwdot Mwdot Zq Mq Zw Mw Ystar Zstar Kstar Mstar Nstar"
DR="Yrdot Krdot Nrdot Yvdot Kvdot Nvdot Yr Kr Nr"
R=$RR/medium
# drift, linear derivatives: beta = 0, 2, 4 deg, no quadratic terms
$FR identify $R/drift_b0.json $R/drift_b2.json $R/drift_b4.json --vehicle $V -o $FD/identify-drift-linear.json \
    --report $FD/identify-drift-linear.md --drop-term $NOT $DR Yvabsv Nvabsv Kvabsv Xvv Zvv Mvv
# drift, the whole sweep with the v|v| terms
$FR identify $R/drift_b*.json --vehicle $V -o $FD/identify-drift-full.json --report $FD/identify-drift-full.md \
    --drop-term $NOT $DR
if ls $RR/arm/arm_*.json >/dev/null 2>&1; then
  RA="Yvdot Kvdot Nvdot Yrdot Krdot Nrdot Yv Kv Nv"
  # arm, linear: r' = 0.1 and 0.2, no quadratic terms
  # the small-r' records that exist (the sail configuration has no record at r' = 0.1: README.md)
  # (the stern-plane configuration has none with the automatic wall: README.md)
  ARMLIN=$(ls $RR/arm/arm_r0.1_b0.json $RR/arm/arm_r0.2_b0.json 2>/dev/null || true)
  rm -f $FD/identify-arm-linear.*
  if [ -n "$ARMLIN" ]; then
    $FR identify $ARMLIN --vehicle $V -o $FD/identify-arm-linear.json \
        --report $FD/identify-arm-linear.md --drop-term $NOT $RA Yrabsr Nrabsr Xrr Zrr Mrr
  fi
  $FR identify $RR/arm/arm_*.json --vehicle $V -o $FD/identify-arm-full.json --report $FD/identify-arm-full.md \
      --drop-term $NOT $RA || true
fi
if ls $RR/pmm/*.json >/dev/null 2>&1; then
  # every record together: the PMM runs give the acceleration derivatives (time domain and harmonic route)
  NOYAW=""; ls $RR/pmm/yaw_*.json >/dev/null 2>&1 || NOYAW="Yrdot Krdot Nrdot"
  NOSWAY=""; ls $RR/pmm/sway_*.json >/dev/null 2>&1 || NOSWAY="Yvdot Kvdot Nvdot"
  $FR identify $RR/pmm/*.json $R/drift_b*.json $RR/arm/arm_*.json --vehicle $V -o $FD/identify-pmm.json \
      --report $FD/identify-pmm.md --drop-term $NOT $NOYAW $NOSWAY
fi
if [ -z "$CFG" ] && ls records/pmm-dt48/*.json >/dev/null 2>&1; then
  # time-step check of the PMM: 48 against 96 steps per period, sway with the static drift records,
  # yaw with the arm records
  for d in pmm pmm-dt48; do
    if ls records/$d/sway_*.json >/dev/null 2>&1; then
      $FR identify records/$d/sway_*.json $R/drift_b*.json --vehicle $V -o $FD/identify-sway-$d.json \
          --report $FD/identify-sway-$d.md --drop-term $NOT Yrdot Krdot Nrdot Yr Kr Nr
    fi
    if ls records/$d/yaw_*.json >/dev/null 2>&1; then
      $FR identify records/$d/yaw_*.json $RR/arm/arm_*.json --vehicle $V -o $FD/identify-yaw-$d.json \
          --report $FD/identify-yaw-$d.md --drop-term $NOT Yvdot Kvdot Nvdot Yv Kv Nv
    fi
  done
fi
