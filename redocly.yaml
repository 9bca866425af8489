# Configuration of `npx @redocly/cli lint openapi.yaml` (tools/openapi/check.sh lint runs the
# pinned version in the tests): the recommended rules, with request and response examples
# validated against their schemas as errors.
extends:
  - recommended
rules:
  no-invalid-media-type-examples:
    severity: error
    allowAdditionalProperties: false
  no-invalid-schema-examples: error
  no-invalid-parameter-examples: error
