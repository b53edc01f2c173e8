%YAML:1.0
---
format: 1
database: "object_db.yml.gz"
objects:
   -
      id: 1
      name: juice-box
      face: top
      image: "images/1-juice-box-top.png"
      width_m: 4.0000000000000001e-02
      height_m: 6.5000000000000002e-02
      features: 339
   -
      id: 1
      name: juice-box
      face: end
      image: "images/1-juice-box-end.png"
      width_m: 4.0000000000000001e-02
      height_m: 1.3000000000000000e-01
      features: 754
   -
      id: 1
      name: juice-box
      face: side
      image: "images/1-juice-box-side.png"
      width_m: 6.5000000000000002e-02
      height_m: 1.3000000000000000e-01
      features: 771
   -
      id: 4
      name: book
      face: top
      image: "images/4-book-top.png"
      width_m: 2.9999999999999999e-02
      height_m: 1.4999999999999999e-01
      features: 523
   -
      id: 4
      name: book
      face: end
      image: "images/4-book-end.png"
      width_m: 2.9999999999999999e-02
      height_m: 2.0999999999999999e-01
      features: 723
   -
      id: 4
      name: book
      face: side
      image: "images/4-book-side.png"
      width_m: 1.4999999999999999e-01
      height_m: 2.0999999999999999e-01
      features: 944
   -
      id: 5
      name: cereal-box
      face: top
      image: "images/5-cereal-box-top.png"
      width_m: 1.2000000000000000e-01
      height_m: 1.9000000000000000e-01
      features: 1146
   -
      id: 5
      name: cereal-box
      face: end
      image: "images/5-cereal-box-end.png"
      width_m: 1.2000000000000000e-01
      height_m: 2.7000000000000002e-01
      features: 1814
   -
      id: 5
      name: cereal-box
      face: side
      image: "images/5-cereal-box-side.png"
      width_m: 1.9000000000000000e-01
      height_m: 2.7000000000000002e-01
      features: 1738
   -
      id: 15
      name: shoe-box
      face: top
      image: "images/15-shoe-box-top.png"
      width_m: 1.7999999999999999e-01
      height_m: 2.9999999999999999e-01
      features: 2332
   -
      id: 15
      name: shoe-box
      face: end
      image: "images/15-shoe-box-end.png"
      width_m: 1.7999999999999999e-01
      height_m: 1.1000000000000000e-01
      features: 1255
   -
      id: 15
      name: shoe-box
      face: side
      image: "images/15-shoe-box-side.png"
      width_m: 2.9999999999999999e-01
      height_m: 1.1000000000000000e-01
      features: 1943
   -
      id: 16
      name: cracker-box
      face: top
      image: "images/16-cracker-box-top.png"
      width_m: 5.9999999999999998e-02
      height_m: 1.6000000000000000e-01
      features: 953
   -
      id: 16
      name: cracker-box
      face: end
      image: "images/16-cracker-box-end.png"
      width_m: 5.9999999999999998e-02
      height_m: 2.0999999999999999e-01
      features: 1092
   -
      id: 16
      name: cracker-box
      face: side
      image: "images/16-cracker-box-side.png"
      width_m: 1.6000000000000000e-01
      height_m: 2.0999999999999999e-01
      features: 1176
   -
      id: 17
      name: spice-jar
      face: label
      image: "images/17-spice-jar-label.png"
      width_m: 1.5707963267948966e-01
      height_m: 1.0000000000000001e-01
      features: 2898
   -
      id: 18
      name: tea-tin
      face: label
      image: "images/18-tea-tin-label.png"
      width_m: 2.3561944901923448e-01
      height_m: 1.2000000000000000e-01
      features: 3612
