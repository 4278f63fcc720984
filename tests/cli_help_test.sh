#!/usr/bin/env bash
# `skjump help` lists every command, each `skjump <command> --help` works, and an unknown command
# or option exits 2 with a message.
set -euo pipefail
SKJUMP=$1
fail() { echo "FAIL: $*" >&2; exit 1; }
listing=$("$SKJUMP" help)
[ "$listing" = "$("$SKJUMP")" ] || fail "'skjump help' and 'skjump' print different listings"
commands=(segments athlete synth aero aero-fit simulate calibrate force kinematics track digitize import-landmarks study db
          analyze demo overlay compare)
for command in "${commands[@]}"; do
  echo "$listing" | grep -Eq "^  $command( |$)" || fail "'skjump help' does not list $command"
  "$SKJUMP" "$command" --help > /dev/null || fail "'skjump $command --help' failed"
done
"$SKJUMP" athlete init --help > /dev/null || fail "'skjump athlete init --help' failed"
listed=$(echo "$listing" | sed -n '/^Subcommands:/,$p' | grep -Ec '^  [a-z]')
[ "$listed" -eq $(( ${#commands[@]} + 1 )) ] || fail "'skjump help' lists $listed commands, expected ${#commands[@]} and help"
set +e
"$SKJUMP" no-such-command > /dev/null 2>&1; [ $? -eq 2 ] || fail "unknown command: exit not 2"
"$SKJUMP" synth --no-such-option > /dev/null 2>&1; [ $? -eq 2 ] || fail "unknown option: exit not 2"
echo "cli help test passed: ${#commands[@]} commands"
