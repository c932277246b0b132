#!/bin/bash
# A virtual cell on one machine: each "host" is a network namespace joined to a switch
# namespace (a Linux bridge) by a veth pair, so DDS between hosts goes over UDP through
# real interfaces, as between machines. Each command run on a host gets its own /dev/shm
# (a tmpfs in a private mount namespace), so Fast DDS's shared-memory transport and
# data-sharing cannot take a shortcut between hosts. Needs root (CAP_NET_ADMIN, CAP_SYS_ADMIN).
#
#   netns_cell.sh up PREFIX [--no-multicast] [--owner PID] HOST[@OFFSET_S]...
#                                                 e.g. up tzc1 camera_pc control_pc@1000 runner
#   netns_cell.sh exec PREFIX HOST CMD [ARG...]   CMD in HOST's netns, with its own /dev/shm
#   netns_cell.sh addr PREFIX HOST                HOST's IPv4 address
#   netns_cell.sh stats PREFIX HOST               "RX_BYTES TX_BYTES" of HOST's eth0
#   netns_cell.sh down PREFIX                     kill what runs there (by pid), delete it all
#   netns_cell.sh sweep                           down every cell whose --owner has died
#
# Hosts are 10.77.0.1, .2, ... on eth0 (/24), in the order given to `up`. PREFIX keeps
# concurrent cells apart: the namespaces are PREFIX-HOST and PREFIX-sw (keep it short).
# Each host has a route to 224.0.0.0/4 on eth0 and the switch floods multicast, so DDS's
# default multicast discovery works. --no-multicast: no such route, and the switch
# forwards no multicast (as managed switches that block it): only a Discovery Server
# lets the participants find each other.
# HOST@OFFSET_S: what runs on HOST sees CLOCK_MONOTONIC shifted by OFFSET_S seconds (a
# time namespace), as machines booted at different times do; stamps taken on one host
# then mean nothing on another unless the code translates them.
# --owner: the process the cell belongs to (a test); `sweep` removes cells whose owner
# died without cleaning up (a test killed by its timeout).
set -euo pipefail

die() { echo "netns_cell.sh: $*" >&2; exit 2; }
usage() { sed -n '2,26p' "$0" | sed 's/^# \{0,1\}//'; }

host_ns() { echo "$1-$2"; }
host_file() { echo "/run/tweezers-cell/$1.hosts"; }  # the host list of a cell, one a line

cmd_up() {
  local prefix=$1; shift
  local multicast=1 owner=
  while [[ ${1:-} == --* ]]; do
    case $1 in
      --no-multicast) multicast=0; shift ;;
      --owner) [[ $# -ge 2 ]] || die "up: --owner needs a pid"; owner=$2; shift 2 ;;
      *) die "up: unknown option '$1'" ;;
    esac
  done
  [[ $# -ge 1 ]] || die "up: name at least one host"
  [[ ! -e /run/netns/$prefix-sw ]] || die "up: a cell '$prefix' exists already"
  local spec
  for spec in "$@"; do
    [[ $spec =~ ^[A-Za-z0-9_]+(@[0-9]+)?$ ]] || die "up: host '$spec' is not NAME or NAME@SECONDS"
  done
  if [[ "$*" == *@* ]] && ! unshare --time --monotonic 1 --fork true 2>/dev/null; then
    die "up: no time namespaces here (Linux 5.6 or later, util-linux 2.36): HOST@SECONDS cannot work"
  fi
  ip netns add "$prefix-sw"
  mkdir -p /run/tweezers-cell
  printf '%s\n' "$@" | tr '@' ' ' >"$(host_file "$prefix")"
  if [[ -n $owner ]]; then echo "$owner" >"/run/tweezers-cell/$prefix.owner"; fi
  ip -n "$prefix-sw" link set lo up
  ip -n "$prefix-sw" link add br0 type bridge mcast_snooping 0
  ip -n "$prefix-sw" link set br0 up
  local i=0 h ns
  for spec in "$@"; do
    i=$((i + 1))
    h=${spec%@*}
    ns=$(host_ns "$prefix" "$h")
    ip netns add "$ns"
    ip -n "$ns" link set lo up
    ip -n "$prefix-sw" link add "p$i" type veth peer name eth0 netns "$ns"
    ip -n "$prefix-sw" link set "p$i" master br0 up
    if [[ $multicast == 0 ]]; then ip netns exec "$prefix-sw" bridge link set dev "p$i" mcast_flood off; fi
    ip -n "$ns" addr add "10.77.0.$i/24" dev eth0
    ip -n "$ns" link set eth0 up
    # The route to DDS's discovery group 239.255.0.1 for a socket that names no interface
    # (Fast DDS 2.9 names one on its multicast sockets and worked without it).
    if [[ $multicast == 1 ]]; then ip -n "$ns" route add 224.0.0.0/4 dev eth0; fi
  done
}

cmd_exec() {
  local prefix=$1 host=$2; shift 2
  [[ $# -ge 1 ]] || die "exec: no command"
  local ns; ns=$(host_ns "$prefix" "$host")
  [[ -e /run/netns/$ns ]] || die "exec: no host '$host' in cell '$prefix'"
  local offset=0 h o
  while read -r h o; do
    if [[ $h == "$host" ]]; then offset=${o:-0}; fi
  done <"$(host_file "$prefix")"
  local timens=()
  # unshare forks for a time namespace; --kill-child passes our death (or SIGTERM) on.
  if [[ $offset != 0 ]]; then timens=(unshare --time --monotonic "$offset" --fork --kill-child=TERM); fi
  # ip netns exec gives the command a mount namespace of its own (slave to the host's):
  # the tmpfs on /dev/shm is seen by this command and its children only, and goes away
  # with them.
  exec ip netns exec "$ns" "${timens[@]}" /bin/sh -c \
    'mount -t tmpfs -o size=1g,mode=1777 tweezers-shm /dev/shm && exec "$@"' sh "$@"
}

cmd_addr() {
  local prefix=$1 host=$2 i=0 h
  while read -r h _; do
    i=$((i + 1))
    if [[ $h == "$host" ]]; then echo "10.77.0.$i"; return; fi
  done <"$(host_file "$prefix")"
  die "addr: no host '$host' in cell '$prefix'"
}

cmd_stats() {
  local ns; ns=$(host_ns "$1" "$2")
  [[ -e /run/netns/$ns ]] || die "stats: no host '$2' in cell '$1'"
  ip netns exec "$ns" sh -c 'cd /sys/class/net/eth0/statistics && echo $(cat rx_bytes tx_bytes)'
}

cmd_down() {
  local prefix=$1 h ns pids
  local hosts=()
  if [[ -f $(host_file "$prefix") ]]; then mapfile -t hosts < <(cut -d' ' -f1 "$(host_file "$prefix")"); fi
  for h in "${hosts[@]}"; do
    ns=$(host_ns "$prefix" "$h")
    [[ -e /run/netns/$ns ]] || continue
    # Whatever still runs on the host: TERM, then KILL (by pid, in this cell only).
    pids=$(ip netns pids "$ns" || true)
    if [[ -n $pids ]]; then
      kill -TERM $pids 2>/dev/null || true
      for _ in 1 2 3 4 5 6 7 8 9 10; do
        sleep 0.3
        pids=$(ip netns pids "$ns" || true)
        [[ -n $pids ]] || break
      done
      if [[ -n $pids ]]; then kill -KILL $pids 2>/dev/null || true; fi
    fi
    ip netns del "$ns" || true
  done
  # Deleting the switch namespace deletes its veth ends, and with them the hosts' eth0.
  if [[ -e /run/netns/$prefix-sw ]]; then ip netns del "$prefix-sw" || true; fi
  rm -f "$(host_file "$prefix")" "/run/tweezers-cell/$prefix.owner"
}

cmd_sweep() {
  local f prefix owner
  for f in /run/tweezers-cell/*.owner; do
    [[ -e $f ]] || continue
    prefix=$(basename "$f" .owner)
    owner=$(cat "$f")
    if ! kill -0 "$owner" 2>/dev/null; then
      echo "netns_cell.sh: removing cell '$prefix' (owner $owner is gone)" >&2
      cmd_down "$prefix"
    fi
  done
}

[[ $# -ge 1 ]] || { usage; exit 2; }
case $1 in
  -h | --help) usage ;;
  up) [[ $# -ge 3 ]] || die "usage: up PREFIX HOST..."; shift; cmd_up "$@" ;;
  exec) [[ $# -ge 4 ]] || die "usage: exec PREFIX HOST CMD..."; shift; cmd_exec "$@" ;;
  addr) [[ $# -eq 3 ]] || die "usage: addr PREFIX HOST"; shift; cmd_addr "$@" ;;
  stats) [[ $# -eq 3 ]] || die "usage: stats PREFIX HOST"; shift; cmd_stats "$@" ;;
  down) [[ $# -eq 2 ]] || die "usage: down PREFIX"; shift; cmd_down "$@" ;;
  sweep) cmd_sweep ;;
  *) usage; exit 2 ;;
esac
