#!/usr/bin/env bash
# The whole test suite: installs the system packages the tests need when they are missing, then
# typechecks and runs every test. Nothing is skipped silently: a missing package is installed or
# the run stops and says what to install.
set -euo pipefail
cd "$(dirname "$0")/.."

# Debian package → a command it provides.
# chromium: the editor's browser tests (e2e/) drive Debian's /usr/bin/chromium with playwright-core.
declare -A needs=( [mosquitto]=mosquitto [openssl]=openssl [chromium]=chromium )
missing=()
for pkg in "${!needs[@]}"; do
  bin=${needs[$pkg]}
  command -v "$bin" >/dev/null 2>&1 || [ -x "/usr/sbin/$bin" ] || missing+=("$pkg")
done

if [ ${#missing[@]} -gt 0 ]; then
  if command -v apt-get >/dev/null 2>&1; then
    if [ "$(id -u)" -eq 0 ]; then sudo=""; elif command -v sudo >/dev/null 2>&1; then sudo="sudo"; else
      echo "The tests need: ${missing[*]}. Run as root or install them: apt-get install ${missing[*]}" >&2; exit 1
    fi
    echo "Installing test dependencies: ${missing[*]}"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  else
    echo "The tests need these system packages: ${missing[*]}" >&2
    echo "  macOS: brew install ${missing[*]}   Fedora: dnf install ${missing[*]}" >&2
    exit 1
  fi
fi

npm run --silent typecheck
# Lint and format check (Biome, biome.json), no writes: `npm run format` fixes the formatting.
npm run --silent check:style
# No import cycles, type-only ones included: types → kinds → algorithms, never back.
npm run --silent check:cycles
# The browser tests run against the built editor; build it now so they test these sources.
npm run --silent build:editor >/dev/null
# Tests run in random order, so none can lean on what another left behind. The seed is printed so
# a failing order can be run again: SKILLFLOW_TEST_SEED=<seed> npm test.
seed=${SKILLFLOW_TEST_SEED:-$RANDOM}
echo "Test order: shuffled with seed $seed (again: SKILLFLOW_TEST_SEED=$seed npm test)"
npx vitest run --sequence.shuffle --sequence.seed="$seed" "$@"
