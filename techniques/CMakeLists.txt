# Techniques are added one folder each (see docs/ARCHITECTURE.md).
