# "paper/hold_sphere.yaml" is not beside this file: it is found on the search path
# (INHAND_PATH, then the repository's scenarios/)
include: paper/hold_sphere.yaml
name: include_search
duration: 1.0
