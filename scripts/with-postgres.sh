#!/usr/bin/env bash
# Runs a command beside a throwaway PostgreSQL server, for the tests of the shared job store:
# installs Debian's `postgresql` when no server binaries are found, runs `initdb` into a
# temporary directory, starts the server on a free local port (loopback only, a socket in the
# same directory), creates the database `hdnf_test`, and runs the command with
#   HDNF_TEST_POSTGRES=postgres://hdnf@127.0.0.1:PORT/hdnf_test
# Then it stops the server and removes the directory, whatever the command did.
#   scripts/with-postgres.sh COMMAND [ARGS...]
set -euo pipefail
[ $# -gt 0 ] || { echo "usage: scripts/with-postgres.sh COMMAND [ARGS...]" >&2; exit 2; }

pg_bin() {
  local d
  for d in /usr/lib/postgresql/*/bin; do
    if [ -x "$d/initdb" ] && [ -x "$d/pg_ctl" ]; then echo "$d"; return 0; fi
  done
  return 1
}
if ! bin=$(pg_bin); then
  echo "== installing PostgreSQL (Debian's postgresql package)" >&2
  sudo=(); [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq postgresql > /dev/null
  bin=$(pg_bin)
fi

dir=$(mktemp -d "${TMPDIR:-/tmp}/hdnf-pg.XXXXXX")
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
# initdb refuses to run as root: then the server runs as the `postgres` user.
as_pg=()
if [ "$(id -u)" -eq 0 ]; then
  id postgres > /dev/null 2>&1 || useradd --system --no-create-home postgres
  chown postgres "$dir"
  as_pg=(runuser -u postgres --)
fi
cleanup() {
  "${as_pg[@]}" "$bin/pg_ctl" -D "$dir/data" -m immediate -w stop > /dev/null 2>&1 || true
  rm -rf "$dir"
}
trap cleanup EXIT
"${as_pg[@]}" "$bin/initdb" -D "$dir/data" -U hdnf --auth=trust -E UTF8 > "$dir/initdb.log" 2>&1 \
  || { cat "$dir/initdb.log" >&2; exit 1; }
# fsync off: a test database, thrown away after; 300 connections for the replica tests.
"${as_pg[@]}" "$bin/pg_ctl" -D "$dir/data" -l "$dir/server.log" -w \
  -o "-p $port -k $dir -c listen_addresses=127.0.0.1 -c fsync=off -c max_connections=300" start > /dev/null \
  || { cat "$dir/server.log" >&2; exit 1; }
"${as_pg[@]}" "$bin/psql" -h 127.0.0.1 -p "$port" -U hdnf -d postgres -qc 'CREATE DATABASE hdnf_test' > /dev/null
echo "== PostgreSQL $("$bin/postgres" --version | awk '{print $3}') on 127.0.0.1:$port (throwaway, in $dir)" >&2
export HDNF_TEST_POSTGRES="postgres://hdnf@127.0.0.1:$port/hdnf_test"
status=0
"$@" || status=$?
exit $status
