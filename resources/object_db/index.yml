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
      features: 288
   -
      id: 4
      name: book
      face: top
      image: "images/4-book-top.png"
      width_m: 2.9999999999999999e-02
      height_m: 1.4999999999999999e-01
      features: 175
   -
      id: 5
      name: cereal-box
      face: top
      image: "images/5-cereal-box-top.png"
      width_m: 1.2000000000000000e-01
      height_m: 1.9000000000000000e-01
      features: 838
   -
      id: 15
      name: shoe-box
      face: top
      image: "images/15-shoe-box-top.png"
      width_m: 1.7999999999999999e-01
      height_m: 2.9999999999999999e-01
      features: 900
   -
      id: 16
      name: cracker-box
      face: top
      image: "images/16-cracker-box-top.png"
      width_m: 5.9999999999999998e-02
      height_m: 1.6000000000000000e-01
      features: 588
   -
      id: 17
      name: spice-jar
      face: side
      image: "images/17-spice-jar-side.png"
      width_m: 4.3301270189221933e-02
      height_m: 1.0000000000000001e-01
      features: 162
   -
      id: 18
      name: tea-tin
      face: side
      image: "images/18-tea-tin-side.png"
      width_m: 6.4951905283832892e-02
      height_m: 1.2000000000000000e-01
      features: 181
