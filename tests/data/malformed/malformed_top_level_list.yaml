# Malformed: a list at the top of the file instead of a mapping
- liftplan: 1
- name: a list is not a scene
