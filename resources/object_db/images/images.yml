%YAML:1.0
---
format: 1
images:
   -
      id: 1
      name: juice-box
      face: top
      file: "1-juice-box-top.png"
      width_m: 4.0000000000000001e-02
      height_m: 6.5000000000000002e-02
      radius_m: 0.
   -
      id: 1
      name: juice-box
      face: end
      file: "1-juice-box-end.png"
      width_m: 4.0000000000000001e-02
      height_m: 1.3000000000000000e-01
      radius_m: 0.
   -
      id: 1
      name: juice-box
      face: side
      file: "1-juice-box-side.png"
      width_m: 6.5000000000000002e-02
      height_m: 1.3000000000000000e-01
      radius_m: 0.
   -
      id: 4
      name: book
      face: top
      file: "4-book-top.png"
      width_m: 2.9999999999999999e-02
      height_m: 1.4999999999999999e-01
      radius_m: 0.
   -
      id: 4
      name: book
      face: end
      file: "4-book-end.png"
      width_m: 2.9999999999999999e-02
      height_m: 2.0999999999999999e-01
      radius_m: 0.
   -
      id: 4
      name: book
      face: side
      file: "4-book-side.png"
      width_m: 1.4999999999999999e-01
      height_m: 2.0999999999999999e-01
      radius_m: 0.
   -
      id: 5
      name: cereal-box
      face: top
      file: "5-cereal-box-top.png"
      width_m: 1.2000000000000000e-01
      height_m: 1.9000000000000000e-01
      radius_m: 0.
   -
      id: 5
      name: cereal-box
      face: end
      file: "5-cereal-box-end.png"
      width_m: 1.2000000000000000e-01
      height_m: 2.7000000000000002e-01
      radius_m: 0.
   -
      id: 5
      name: cereal-box
      face: side
      file: "5-cereal-box-side.png"
      width_m: 1.9000000000000000e-01
      height_m: 2.7000000000000002e-01
      radius_m: 0.
   -
      id: 15
      name: shoe-box
      face: top
      file: "15-shoe-box-top.png"
      width_m: 1.7999999999999999e-01
      height_m: 2.9999999999999999e-01
      radius_m: 0.
   -
      id: 15
      name: shoe-box
      face: end
      file: "15-shoe-box-end.png"
      width_m: 1.7999999999999999e-01
      height_m: 1.1000000000000000e-01
      radius_m: 0.
   -
      id: 15
      name: shoe-box
      face: side
      file: "15-shoe-box-side.png"
      width_m: 2.9999999999999999e-01
      height_m: 1.1000000000000000e-01
      radius_m: 0.
   -
      id: 16
      name: cracker-box
      face: top
      file: "16-cracker-box-top.png"
      width_m: 5.9999999999999998e-02
      height_m: 1.6000000000000000e-01
      radius_m: 0.
   -
      id: 16
      name: cracker-box
      face: end
      file: "16-cracker-box-end.png"
      width_m: 5.9999999999999998e-02
      height_m: 2.0999999999999999e-01
      radius_m: 0.
   -
      id: 16
      name: cracker-box
      face: side
      file: "16-cracker-box-side.png"
      width_m: 1.6000000000000000e-01
      height_m: 2.0999999999999999e-01
      radius_m: 0.
   -
      id: 17
      name: spice-jar
      face: label
      file: "17-spice-jar-label.png"
      width_m: 1.5707963267948966e-01
      height_m: 1.0000000000000001e-01
      radius_m: 2.5000000000000001e-02
      margin_px: 48
   -
      id: 18
      name: tea-tin
      face: label
      file: "18-tea-tin-label.png"
      width_m: 2.3561944901923448e-01
      height_m: 1.2000000000000000e-01
      radius_m: 3.7499999999999999e-02
      margin_px: 48
