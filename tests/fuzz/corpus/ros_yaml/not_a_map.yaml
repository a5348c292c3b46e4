- image
- resolution
---
image: x
