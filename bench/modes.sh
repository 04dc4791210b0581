#!/usr/bin/env bash
# Mode best against mode paper on every bundled scenario (issue 21, part 4).
#
# Plans each scenarios/*/scenario.yaml with `--mode paper` and `--mode best` for the given seeds
# and prints one Markdown table: placements, coverage, tool path, runtime (total and per phase,
# from solution.json metrics.runtime_s), the best/paper runtime ratio and whether mode best covers
# at least what mode paper covers with no more placements. Run one at a time on a shared machine.
#
#   bench/modes.sh [--seeds 1,2] [--scenarios fetch_table,tiago_hood] [--out DIR]
#                  [--placecover PATH] [--clearance X] [--threads N] [--check [--checker PATH]]
#
# --clearance X plans copies of the scenarios with task.clearance: X (in OUT/scenarios/, relative
# paths made absolute); both modes then use that clearance. --check (issue 23): every plan is
# also exported (`placecover export --format csv --dt 0.001`) and checked independently by
# build/bench/planner/trajectory_check (docs/export.md), one Markdown row each, also in
# OUT/timing_check.md. Exit status: 0 when every plan ran and every check held (whatever the
# table says), 1 when a plan or a check failed (named on stderr), 2 on bad usage.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
seeds=1
scenarios=""
out="$src/out/modes"
placecover="$src/build/placecover"
clearance=""
threads=0
check=""
checker="$src/build/bench/planner/trajectory_check"

usage() {
  sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}
while [ $# -gt 0 ]; do
  case $1 in
    --seeds) seeds=${2:?}; shift 2 ;;
    --scenarios) scenarios=${2:?}; shift 2 ;;
    --out) out=${2:?}; shift 2 ;;
    --placecover) placecover=${2:?}; shift 2 ;;
    --clearance) clearance=${2:?}; shift 2 ;;
    --threads) threads=${2:?}; shift 2 ;;
    --check) check=1; shift ;;
    --checker) checker=${2:?}; shift 2 ;;
    -h | --help) usage ;;
    *) echo "modes.sh: unknown argument '$1'" >&2; usage ;;
  esac
done
[ -x "$placecover" ] || { echo "modes.sh: no placecover binary at $placecover" >&2; exit 2; }
[ -z "$check" ] || [ -x "$checker" ] || { echo "modes.sh: no trajectory_check at $checker" >&2; exit 2; }
if [ -z "$scenarios" ]; then
  names=("$src"/scenarios/*/scenario.yaml)
  names=("${names[@]%/scenario.yaml}")
  names=("${names[@]##*/}")
  scenarios=$(IFS=,; echo "${names[*]}")
fi
mkdir -p "$out"
out=$(cd "$out" && pwd)

# scenario_file NAME: the file to plan (a copy with task.clearance set when --clearance is given).
scenario_file() {
  local orig="$src/scenarios/$1/scenario.yaml"
  [ -f "$orig" ] || { echo "modes.sh: no scenario $orig" >&2; return 1; }
  if [ -z "$clearance" ]; then echo "$orig"; return; fi
  local copy="$out/scenarios/$1/scenario.yaml"
  mkdir -p "$(dirname "$copy")"
  python3 - "$orig" "$copy" "$clearance" <<'EOF'
import os, re, sys
orig, copy, clearance = sys.argv[1], sys.argv[2], sys.argv[3]
base = os.path.dirname(os.path.abspath(orig))
path_key = re.compile(r'(\b(?:robot|mesh|path):\s*)(["\']?)([^\s,}\]#"\']+)\2')

def absolute(m):
    value = m.group(3)
    if not os.path.isabs(value):
        value = os.path.normpath(os.path.join(base, value))
    return m.group(1) + value

lines, in_task, done = [], False, False
for line in open(orig).read().splitlines():
    code, hash_, comment = line.partition(' #')
    if not code.lstrip().startswith('#'):
        line = path_key.sub(absolute, code) + hash_ + comment
    if re.match(r'^task:\s*(#.*)?$', line):
        lines += [line, f'  clearance: {clearance}']
        in_task, done = True, True
        continue
    if in_task and not line.startswith(' ') and line.strip():
        in_task = False
    if in_task and re.match(r'^\s+clearance:', line):
        continue
    if re.match(r'^task:', line):
        sys.exit(f'modes.sh: {orig}: a flow-style task block is not supported')
    lines.append(line)
if not done:
    lines += ['task:', f'  clearance: {clearance}']
open(copy, 'w').write('\n'.join(lines) + '\n')
EOF
  echo "$copy"
}

failed=()
IFS=, read -r -a scenario_list <<<"$scenarios"
IFS=, read -r -a seed_list <<<"$seeds"
for name in "${scenario_list[@]}"; do
  file=$(scenario_file "$name") || { failed+=("$name (scenario)"); continue; }
  for seed in "${seed_list[@]}"; do
    for mode in paper best; do
      dir="$out/$name/$mode-seed$seed"
      mkdir -p "$out/$name"
      echo "modes.sh: $name seed $seed mode $mode" >&2
      if ! "$placecover" plan "$file" --mode "$mode" --seed "$seed" --threads "$threads" \
        --out "$dir" >"$dir.log" 2>&1; then
        echo "modes.sh: plan failed: $name seed $seed mode $mode (log: $dir.log)" >&2
        failed+=("$name seed $seed mode $mode")
      fi
    done
  done
done

python3 - "$out" "$scenarios" "$seeds" "$clearance" <<'EOF' | tee "$out/modes.md"
import json, os, sys
out, clearance = sys.argv[1], sys.argv[4]
scenarios, seeds = sys.argv[2].split(','), sys.argv[3].split(',')
phases = ['reachability', 'verification', 'guard_sampling', 'trajectory_planning', 'tsp']

def load(name, mode, seed):
    path = os.path.join(out, name, f'{mode}-seed{seed}', 'solution.json')
    try:
        return json.load(open(path))['metrics']
    except (OSError, ValueError, KeyError):
        return None

def f(x, digits=1):
    return f'{x:.{digits}f}'

if clearance:
    print(f'task.clearance = {clearance} m in both modes\n')
print('| scenario | seed | mode | placements | coverage % | tool path m | runtime s | '
      'reach s | verif s | guards s | traj s | tsp s | best/paper runtime | best >= paper |')
print('|---|---|---|---|---|---|---|---|---|---|---|---|---|---|')
for name in scenarios:
    for seed in seeds:
        rows = {mode: load(name, mode, seed) for mode in ('paper', 'best')}
        for mode, m in rows.items():
            if m is None:
                print(f'| {name} | {seed} | {mode} | failed | | | | | | | | | | |')
                continue
            rt = m['runtime_s']
            cells = [name, seed, mode, str(m['partial_solutions']), f(100 * m['coverage']),
                     f(m['path_length_m'], 2), f(rt['total'], 2)] + \
                    [f(rt.get(p, 0.0), 2) for p in phases]
            paper = rows['paper']
            if mode == 'best' and paper is not None:
                paper_total = paper['runtime_s']['total']
                ratio = rt['total'] / paper_total if paper_total > 0 else float('inf')
                problems = []
                if m['coverage'] < paper['coverage']:
                    problems.append(f"coverage {f(100 * (m['coverage'] - paper['coverage']))} pts")
                if m['partial_solutions'] > paper['partial_solutions']:
                    extra = m['partial_solutions'] - paper['partial_solutions']
                    problems.append(f'+{extra} placements')
                cells += [f'{ratio:.2f}x', 'yes' if not problems else 'NO: ' + ', '.join(problems)]
            else:
                cells += ['', '']
            print('| ' + ' | '.join(cells) + ' |')
EOF

if [ -n "$check" ]; then
  header=--header
  : >"$out/timing_check.md"
  for name in "${scenario_list[@]}"; do
    file=$(scenario_file "$name") || continue
    for seed in "${seed_list[@]}"; do
      for mode in paper best; do
        dir="$out/$name/$mode-seed$seed"
        [ -f "$dir/solution.json" ] || continue
        csv="$dir/export_1ms.csv"
        if ! "$placecover" export "$dir/solution.json" --format csv --dt 0.001 --out "$csv" ||
          ! "$checker" "$file" "$dir/solution.json" "$csv" $header 2>"$dir.check.log" |
          tee -a "$out/timing_check.md"; then
          failed+=("check $name seed $seed mode $mode (log: $dir.check.log)")
        fi
        header=""
        rm -f "$csv"
      done
    done
  done
fi

if [ ${#failed[@]} -gt 0 ]; then
  printf 'modes.sh: failed: %s\n' "${failed[@]}" >&2
  exit 1
fi
