# The rules openapi-typescript applies while it generates the types: the root redocly.yaml's,
# less operation-4xx-response, which says nothing about types (the lint still checks it,
# with its reasoned exceptions in .redocly.lint-ignore.yaml, which openapi-typescript does not read).
extends:
  - recommended
rules:
  operation-4xx-response: off
