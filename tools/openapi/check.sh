#!/usr/bin/env bash
# Checks openapi.yaml with the pinned tools of tools/openapi/package-lock.json.
#   tools/openapi/check.sh install      npm ci into $ROLLRES_OPENAPI_TOOLS (skipped when current)
#   tools/openapi/check.sh lint         redocly lint openapi.yaml (the root redocly.yaml): no errors
#   tools/openapi/check.sh typescript   openapi-typescript generates the types, tsc --strict compiles them
#   tools/openapi/check.sh examples     every request example is the bundled file and validates (Ajv)
#   tools/openapi/check.sh examples --write   regenerate the examples section from examples/*.json
#   tools/openapi/check.sh units        the US customary request schemas are current (api/units_us.json)
#   tools/openapi/check.sh units --write      regenerate them from the SI schemas
#   tools/openapi/check.sh all          all of the above
# $ROLLRES_OPENAPI_TOOLS (default build/openapi-tools) holds node_modules; ctest passes the
# build directory's. A missing node or npm, or a failed install, fails loudly.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
tools="$(realpath -m "${ROLLRES_OPENAPI_TOOLS:-$root/build/openapi-tools}")"
export REDOCLY_TELEMETRY=off REDOCLY_SUPPRESS_UPDATE_NOTICE=true NO_UPDATE_NOTIFIER=1

die() { echo "openapi check: $*" >&2; exit 1; }

need_node() {
  command -v node >/dev/null || die "node is not installed (Node.js >= 20.19 with npm is needed for the OpenAPI checks)"
  command -v npm >/dev/null || die "npm is not installed (it comes with Node.js >= 20.19)"
  node -e 'const [a,b]=process.versions.node.split(".").map(Number); process.exit(a>20||(a==20&&b>=19)?0:1)' ||
    die "node $(node --version) is too old: @redocly/cli needs >= 20.19"
}

install() {
  need_node
  mkdir -p "$tools"
  local stamp="$tools/.lock.sha256" want
  want="$(sha256sum "$here/package-lock.json" | cut -d' ' -f1)"
  if [[ -f "$stamp" && "$(cat "$stamp")" == "$want" && -d "$tools/node_modules" ]]; then
    echo "openapi check: tools current in $tools"
    return
  fi
  cp "$here/package.json" "$here/package-lock.json" "$tools/"
  (cd "$tools" && npm ci --prefer-offline --no-audit --no-fund --loglevel=error) ||
    die "npm ci failed in $tools (the npm registry must be reachable, or its packages in the npm cache)"
  echo "$want" > "$stamp"
}

bin() {
  local b="$tools/node_modules/.bin/$1"
  [[ -x "$b" ]] || die "$1 is not installed in $tools: run tools/openapi/check.sh install"
  echo "$b"
}

lint() {
  need_node
  (cd "$root" && "$(bin redocly)" lint openapi.yaml --format=stylish)
}

typescript() {
  need_node
  local out
  out="$(mktemp -d)"
  trap 'rm -rf "$out"' RETURN
  "$(bin openapi-typescript)" "$root/openapi.yaml" --redocly "$here/redocly-typescript.yaml" -o "$out/rollres.d.ts"
  [[ -s "$out/rollres.d.ts" ]] || die "openapi-typescript wrote nothing"
  cp "$here/types_use.ts" "$out/"
  "$(bin tsc)" --strict --noEmit --target es2020 --module es2020 --moduleResolution node \
    "$out/rollres.d.ts" "$out/types_use.ts"
  echo "openapi check: TypeScript types generated and compiled ($(wc -l < "$out/rollres.d.ts") lines)"
}

examples() {
  need_node
  node "$here/examples.mjs" "$root" "$tools/node_modules" "$@"
}

units() {
  need_node
  node "$here/units.mjs" "$root" "$tools/node_modules" "$@"
}

case "${1:-all}" in
  install) install ;;
  lint) lint ;;
  typescript) typescript ;;
  examples) examples "${@:2}" ;;
  units) units "${@:2}" ;;
  all) install; units; examples; lint; typescript ;;
  *) die "unknown step '${1}' (install, lint, typescript, examples, units, all)" ;;
esac
