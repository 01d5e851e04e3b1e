# Tests of the minav CLI (exit codes, JSON output).
