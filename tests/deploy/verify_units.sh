#!/bin/bash
# systemd-analyze verify on every unit in config/systemd/, instantiated for a cell, in a
# scratch root holding stand-ins for the executables and the cell's env file (nothing is
# installed on this machine, and systemd need not be PID 1). Any message fails: systemd
# only warns about a directive it cannot parse (a ${VAR} in CPUSchedulingPriority, say)
# and then ignores it. Exit 77 (skipped) without systemd-analyze.
set -euo pipefail
src=${TWEEZERS_SOURCE_DIR:-$(cd "$(dirname "$0")/../.." && pwd)}
command -v systemd-analyze >/dev/null || { echo "systemd-analyze not installed: skipped"; exit 77; }
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
mkdir -p "$root/usr/local/bin" "$root/usr/bin" "$root/etc/systemd/system" "$root/etc/tweezers" \
  "$root/usr/lib/systemd"
cp -r /usr/lib/systemd/system "$root/usr/lib/systemd/"  # sysinit.target and the like
cp "$src"/config/systemd/*@.service "$root/etc/systemd/system/"
cp "$src/config/systemd/cell.env.example" "$root/etc/tweezers/cell.env"
status=0
for unit in "$src"/config/systemd/*@.service; do
  name=$(basename "$unit" @.service)
  exe=$(sed -n 's/^ExecStart=\([^ ]*\).*/\1/p' "$unit")
  printf '#!/bin/sh\n' >"$root$exe"
  chmod +x "$root$exe"
  out=$(systemd-analyze --root="$root" verify "$name@cell.service" 2>&1) || status=1
  if [[ -n $out ]]; then
    echo "$name@.service:"; echo "$out"; status=1
  else
    echo "$name@.service: ok"
  fi
done
exit $status
