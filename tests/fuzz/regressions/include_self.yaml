include: input.yaml
name: loop
