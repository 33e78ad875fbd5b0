# Redocly CLI configuration for `redocly lint openapi.yaml`
# (tests/contract/check_contract.sh runs it; the version is pinned in package.json).
extends:
  - recommended
rules:
  # Redocly resolves a $ref inside a schema file against that file's $id
  # (https://aerod.example/schemas/...), which is a name, not a place it can
  # fetch, so it cannot check the examples against schemas that reference
  # each other. tests/contract/check_contract.sh checks every example of
  # openapi.yaml against its schema with python3-jsonschema instead.
  no-invalid-media-type-examples: off
