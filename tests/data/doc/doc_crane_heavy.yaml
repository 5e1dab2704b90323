# Overrides of doc_crane.yaml: a heavier column (document_test, include order).
bodies:
  column:
    mass: 80 t
