#!/bin/sh
# test.sh — the README's test command: installs missing packages (as root;
# otherwise prints the command), then builds everything and runs every test.
# The last line is "N passed, N failed".
set -eu
cd "$(dirname "$0")/.."
sh tools/deps.sh test
make -s test
