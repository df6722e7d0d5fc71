name: missing_include
include: no_such_base.yaml
