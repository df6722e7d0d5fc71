name: two_documents
object:
  mass: 0.05
---
object:
  mass: -5
