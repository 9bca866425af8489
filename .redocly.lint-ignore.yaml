# Redocly lint exceptions, each with its reason. Nothing else is ignored.
openapi.yaml:
  # These GETs take no parameters and no body: they have no client error to document
  # (another method is a 405 on any path, which is not an operation's response).
  operation-4xx-response:
    - '#/paths/~1v1~1examples/get/responses'
    - '#/paths/~1livez/get/responses'
    - '#/paths/~1readyz/get/responses'
    - '#/paths/~1metrics/get/responses'
    - '#/paths/~1openapi.yaml/get/responses'
    - '#/paths/~1ui/get/responses'
