# Redocly CLI configuration for `redocly lint openapi.yaml`
# (tests/contract/check_contract.sh runs it; the version is pinned in package.json).
extends:
  - recommended
rules:
  # The recommended rule, with one option: by default it checks examples as
  # if every object schema forbade properties it does not list, which is
  # wrong for the schemas that only add limits to some properties of an
  # object (vehicle.json's per-unit limits) and gives 57 false warnings.
  # The schemas forbid unknown properties themselves (additionalProperties:
  # false), so the examples are still checked against that.
  no-invalid-media-type-examples:
    severity: warn
    allowAdditionalProperties: true
