#!/usr/bin/env bash
# test_downtime_cli.sh LEEWARD: issue 17 on the real program, `leeward downtime CASE -o DIR`:
#  - downtime.csv starts with layout,criterion,quantity,limit,unit,exceedance_pct, one row per
#    layout and criterion in use plus 'any' (the downtime); downtime_by_sea_state.csv has a row
#    per layout and climate row; the 'any' row equals the sum of the probabilities of the rows
#    marked exceeded; downtime_target.csv names the shortest breakwater meeting the target;
#    the plots and summary.md;
#  - bad input is refused with file:line (climate table) or file:line:column (case keys), exit
#    3 (5 for a missing file), and nothing is written.
set -u
leeward="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
ok() { passed=$((passed + 1)); }
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }

cat > "$work/case.yaml" <<'YAML'
water: {depth: 14.0, density: 1025.0, gravity: 9.81}
breakwater: {length: 800.0, distance_from_coast: 600.0, crest_height: 2.0, crest_width: 10.0,
             seaward_slope: "1:1.5", type: rubble_mound}
coast: {type: beach, slope: "1:40"}
sea_state: {spectrum: pierson_moskowitz, hs: 2.0, tp_s: 12.0}
terminal:
  study: {breakwater_lengths: [600.0, 1000.0], crest_heights: [2.0], shores: ["1:40"],
          directions_deg: [45.0]}
climate: {file: climate.csv}
downtime: {target_pct: 40, duration_h: 3, loads: {fender_rated_reaction: 3.0e6}}
YAML
cat > "$work/climate.csv" <<'CSV'
hs_m,tp_s,direction_deg,occurrence_hours
0.5,10,-45,400
1.0,10,-45,300
1.5,12,-45,200
2.5,12,-45,100
CSV
if "$leeward" downtime "$work/case.yaml" -o "$work/out" -q > "$work/stdout" 2> "$work/stderr"; then ok; else
    bad "downtime run exited $?: $(cat "$work/stderr")"; fi
d="$work/out"
h=$(head -n 1 "$d/downtime.csv" 2>/dev/null)
case "$h" in "layout,criterion,quantity,limit,unit,exceedance_pct"|"layout,criterion,quantity,limit,unit,exceedance_pct,"*) ok ;;
*) bad "downtime.csv header '$h'" ;; esac
h=$(head -n 1 "$d/downtime_by_sea_state.csv" 2>/dev/null)
case "$h" in "layout,line,hs_m,tp_s,direction_deg,probability,governing,governing_ratio,motion_ratio,load_ratio,exceeded"*) ok ;;
*) bad "downtime_by_sea_state.csv header '$h'" ;; esac
# 2 layouts x 4 climate rows, complete
n=$(awk -F, 'NR==1{nf=NF; next} NF==nf{c++} END{print c+0}' "$d/downtime_by_sea_state.csv")
if [ "$n" = 8 ]; then ok; else bad "downtime_by_sea_state.csv: $n complete rows, expected 8"; fi
# gas carrier criteria (surge, sway, roll, pitch, yaw), tail tension, fender, any: 8 per layout
n=$(awk -F, 'NR>1{c++} END{print c+0}' "$d/downtime.csv")
if [ "$n" = 16 ]; then ok; else bad "downtime.csv: $n rows, expected 16"; fi
for L in L600_R2_1:40 L1000_R2_1:40; do
    any=$(awk -F, -v L="$L" '$1==L && $2=="any" {print $6}' "$d/downtime.csv")
    sum=$(awk -F, -v L="$L" 'NR==1{for(i=1;i<=NF;i++) {if($i=="probability") p=i; if($i=="exceeded") e=i}; next}
        $1==L {s += $p * $e} END {printf "%.10g", 100*s}' "$d/downtime_by_sea_state.csv")
    if awk -v a="$any" -v b="$sum" 'BEGIN{exit !(a != "" && (a-b < 1e-9 && b-a < 1e-9))}'; then ok; else
        bad "$L: downtime $any % is not the sum of the exceeded rows' probabilities ($sum %)"; fi
done
# hours normalised: probabilities 0.4, 0.3, 0.2, 0.1
p=$(awk -F, 'NR==2{print $6}' "$d/downtime_by_sea_state.csv")
if [ "$p" = "0.4" ]; then ok; else bad "occurrence hours not normalised: first probability $p"; fi
# the target layout: the shortest L_b whose downtime is at most 40 %
want=$(awk -F, 'NR>1 && $4 <= 40 {if (best == "" || $1 < best) best = $1} END{print best}' "$d/downtime_layouts.csv")
got=$(awk -F, 'NR==2{print $3}' "$d/downtime_target.csv" 2>/dev/null)
if [ "$(head -n 1 "$d/downtime_target.csv" 2>/dev/null)" = "shore,target_pct,breakwater_length,crest_height,downtime_pct,met" ]; then ok; else bad "downtime_target.csv header"; fi
if [ -z "$want" ]; then want=nan; fi
if [ "$got" = "$want" ]; then ok; else bad "target layout L_b '$got', expected '$want'"; fi
# the loads: long-crested climate, so every row's line and fender loads are response statistics
# of their own transfer functions (load_statistics = response), with sigma written, and the
# summary says which model the loads used
n=$(awk -F, 'NR==1{for(i=1;i<=NF;i++) {if($i=="load_statistics") c=i; if($i=="tension_sd") t=i}; next}
    c && t && $c=="response" && $t > 0 {k++} END{print k+0}' "$d/downtime_by_sea_state.csv")
if [ "$n" = 8 ]; then ok; else bad "downtime_by_sea_state.csv: $n rows with load_statistics response and tension_sd > 0, expected 8"; fi
if grep -q "line and fender loads are response statistics" "$d/summary.md" 2>/dev/null; then ok; else
    bad "summary.md does not say the loads are response statistics"; fi
for f in downtime.csv downtime_by_sea_state.csv downtime_layouts.csv downtime_target.csv; do
    if grep -qF -- "- \`$f\`" "$d/summary.md" 2>/dev/null; then ok; else bad "summary.md does not list $f"; fi
done
if command -v gnuplot >/dev/null 2>&1; then
    for png in downtime_vs_length.png downtime_vs_crest.png; do
        sig=$(head -c 8 "$d/$png" 2>/dev/null | od -An -tx1 | tr -d ' \n')
        if [ "$sig" = "89504e470d0a1a0a" ]; then ok; else bad "$png was not drawn"; fi
    done
fi

# refusals: exit code, file:line in the message, no output folder
refuse() { # refuse NAME EXIT PATTERN: run the case.yaml in $work/$NAME
    local name="$1" code="$2" pat="$3" rc
    "$leeward" downtime "$work/$name/case.yaml" -o "$work/$name/out" -q > "$work/stdout" 2> "$work/stderr"
    rc=$?
    if [ "$rc" = "$code" ]; then ok; else bad "$name: exit $rc, expected $code: $(cat "$work/stderr")"; fi
    if grep -qE -- "$pat" "$work/stderr"; then ok; else bad "$name: message '$(cat "$work/stderr")' lacks /$pat/"; fi
    if [ -e "$work/$name/out" ]; then bad "$name: wrote $work/$name/out"; else ok; fi
}
mk() { # mk NAME CLIMATE_TEXT [SED]: a copy of the case with its own climate table
    mkdir -p "$work/$1"
    sed "${3:-s/^//}" "$work/case.yaml" > "$work/$1/case.yaml"
    printf '%s' "$2" > "$work/$1/climate.csv"
}
mk sum 'hs_m,tp_s,direction_deg,probability
1,10,-45,0.5
2,10,-45,0.4
'
refuse sum 3 'climate\.csv:3: the probabilities of the 2 rows sum to 0\.9'
mk neg 'hs_m,tp_s,direction_deg,probability
1,10,-45,1.2
2,10,-45,-0.2
'
refuse neg 3 'climate\.csv:2:10: probability = 1\.2'
mk dir 'hs_m,tp_s,direction_deg,probability
1,10,-45,0.5
2,10,200,0.5
'
refuse dir 3 'climate\.csv:3:6: direction_deg = 200'
mk offshore 'hs_m,tp_s,direction_deg,probability
1,10,-45,0.5
2,10,45,0.5
'
refuse offshore 3 'climate\.csv:3: direction_deg = 45: the terminal model takes waves travelling toward the coast'
mk token 'hs_m,tp_s,direction_deg,probability
1,ten,-45,1
'
refuse token 3 "climate\.csv:2:3: tp_s 'ten' is not a number"
mk missing 'x' 's/climate.csv/nowhere.csv/'
refuse missing 5 'nowhere\.csv'
mk target 'hs_m,tp_s,direction_deg,probability
1,10,-45,1
' 's/target_pct: 40/target_pct: 140/'
refuse target 3 'case\.yaml:10:[0-9]+: .*downtime\.target_pct = 140: must be in \[0, 100\]'
mk ship 'hs_m,tp_s,direction_deg,probability
1,10,-45,1
' 's/target_pct: 40/target_pct: 40, ship_type: submarine/'
refuse ship 3 "case\.yaml:10:[0-9]+: key 'downtime\.ship_type'.*submarine.*gas_carrier"
mk both 'hs_m,tp_s,direction_deg,probability
1,10,-45,1
' 's/target_pct: 40/target_pct: 40, limits: {surge_peak_to_peak_m: 1.0, surge_amplitude_m: 0.5}/'
refuse both 3 'case\.yaml:10:[0-9]+: give surge_peak_to_peak_m or surge_amplitude_m, not both'

echo "test_downtime_cli: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
