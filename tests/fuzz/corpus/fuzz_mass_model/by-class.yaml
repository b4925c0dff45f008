%YAML:1.0
---
version: 1
units: "area mm^2 -> mass mg: M = a A + b (thesis eq. 4.12)"
kind: by-class
both:
   a: 1.8065
   b: -2.2819
broken:
   a: 1.8804
   b: -2.3564
head:
   a: 2.1805
   b: -6.4688
