#!/usr/bin/env bash
# Python environments for the process-backend envs (docs/process-env.md).
#
#   scripts/process-envs.sh install [DIR]   create/refresh the venv at DIR
#   scripts/process-envs.sh env [DIR]       print export lines for monologue:
#       eval "$(scripts/process-envs.sh env)"
#
# DIR defaults to ${MONOLOGUE_VENV_DIR:-$HOME/.cache/monologue/process-envs}.
# The venv holds textworld-express (TextWorldExpress; its engine is a bundled
# JAR that needs Java 17 or newer) and gymnasium (FrozenLake), pinned exactly,
# and the classical planners benches/planning_compare.py measures against
# (pyperplan, Fast Downward from the up-fast-downward wheel, unified-planning
# to validate plans).
set -euo pipefail

TWX_VERSION="1.1.0"
GYM_VERSION="1.4.0"
PYPERPLAN_VERSION="2.1"
UPFD_VERSION="1.0.0"
UP_VERSION="1.3.0"

usage() {
    echo "usage: $0 install|env [DIR]" >&2
    exit 2
}

[[ $# -ge 1 && $# -le 2 ]] || usage
cmd="$1"
dir="${2:-${MONOLOGUE_VENV_DIR:-$HOME/.cache/monologue/process-envs}}"
[[ "$dir" == /* ]] || dir="$PWD/$dir"

check_java() {
    if ! command -v java >/dev/null 2>&1; then
        echo "error: java not found. TextWorldExpress needs Java 17 or newer." >&2
        echo "  Debian/Ubuntu: sudo apt-get install default-jre-headless" >&2
        echo "  (or any OpenJDK >= 17 on PATH)" >&2
        return 1
    fi
    local line major
    line="$(java -version 2>&1 | head -n 1)"
    # openjdk version "17.0.15" ...  |  java version "1.8.0_392" ...
    major="$(sed -E 's/^[^"]*"([0-9]+)(\.([0-9]+))?.*/\1 \3/' <<<"$line")"
    read -r first second <<<"$major"
    if [[ "$first" == "1" ]]; then first="${second:-0}"; fi
    if ! [[ "$first" =~ ^[0-9]+$ ]] || (( first < 17 )); then
        echo "error: TextWorldExpress needs Java 17 or newer; found: $line" >&2
        echo "  Debian/Ubuntu: sudo apt-get install default-jre-headless" >&2
        return 1
    fi
    echo "java ok: $line" >&2
}

installed_ok() {
    [[ -x "$dir/bin/python" ]] || return 1
    "$dir/bin/python" - "$TWX_VERSION" "$GYM_VERSION" "$PYPERPLAN_VERSION" "$UPFD_VERSION" "$UP_VERSION" <<'EOF' >/dev/null 2>&1
import sys
from importlib.metadata import version
ok = (version("textworld-express") == sys.argv[1] and version("gymnasium") == sys.argv[2]
      and version("pyperplan") == sys.argv[3] and version("up-fast-downward") == sys.argv[4]
      and version("unified-planning") == sys.argv[5])
sys.exit(0 if ok else 1)
EOF
}

case "$cmd" in
    install)
        check_java
        if installed_ok; then
            echo "already installed in $dir (textworld-express==$TWX_VERSION, gymnasium==$GYM_VERSION, pyperplan==$PYPERPLAN_VERSION, up-fast-downward==$UPFD_VERSION, unified-planning==$UP_VERSION)" >&2
            exit 0
        fi
        python="${PYTHON:-python3}"
        if [[ ! -x "$dir/bin/python" ]]; then
            echo "creating venv $dir with $python" >&2
            mkdir -p "$(dirname "$dir")"
            "$python" -m venv "$dir"
        fi
        "$dir/bin/python" -m pip install --quiet --disable-pip-version-check \
            "textworld-express==$TWX_VERSION" "gymnasium==$GYM_VERSION" \
            "pyperplan==$PYPERPLAN_VERSION" "up-fast-downward==$UPFD_VERSION" "unified-planning==$UP_VERSION"
        installed_ok || { echo "error: install in $dir did not give the pinned versions" >&2; exit 1; }
        echo "installed in $dir (textworld-express==$TWX_VERSION, gymnasium==$GYM_VERSION, pyperplan==$PYPERPLAN_VERSION, up-fast-downward==$UPFD_VERSION, unified-planning==$UP_VERSION)" >&2
        ;;
    env)
        if [[ ! -x "$dir/bin/python" ]]; then
            echo "warning: no venv at $dir yet; run: $0 install${2:+ $2}" >&2
        fi
        printf 'export MONOLOGUE_TWX_PYTHON=%q\n' "$dir/bin/python"
        printf 'export MONOLOGUE_GYM_PYTHON=%q\n' "$dir/bin/python"
        printf 'export MONOLOGUE_PLANNING_PYTHON=%q\n' "$dir/bin/python"
        fd="$(ls "$dir"/lib/python3*/site-packages/up_fast_downward/downward/fast-downward.py 2>/dev/null | head -n 1 || true)"
        printf 'export MONOLOGUE_FAST_DOWNWARD=%q\n' "${fd:-$dir/lib/python3/site-packages/up_fast_downward/downward/fast-downward.py}"
        ;;
    *)
        usage
        ;;
esac
