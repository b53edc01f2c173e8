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
      id: 2
      name: red-cube
      face: top
      file: "2-red-cube-top.png"
      width_m: 5.0000000000000003e-02
      height_m: 5.0000000000000003e-02
      radius_m: 0.
      plain: 1
   -
      id: 2
      name: red-cube
      face: end
      file: "2-red-cube-end.png"
      width_m: 5.0000000000000003e-02
      height_m: 5.0000000000000003e-02
      radius_m: 0.
      plain: 1
   -
      id: 2
      name: red-cube
      face: side
      file: "2-red-cube-side.png"
      width_m: 5.0000000000000003e-02
      height_m: 5.0000000000000003e-02
      radius_m: 0.
      plain: 1
   -
      id: 3
      name: blue-mug
      face: top
      file: "3-blue-mug-top.png"
      width_m: 7.8000000000000000e-02
      height_m: 7.8000000000000000e-02
      radius_m: 3.9000000000000000e-02
      plain: 1
   -
      id: 3
      name: blue-mug
      face: side
      file: "3-blue-mug-side.png"
      width_m: 7.8000000000000000e-02
      height_m: 9.5000000000000001e-02
      radius_m: 3.9000000000000000e-02
      plain: 1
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
      id: 6
      name: wooden-block
      face: top
      file: "6-wooden-block-top.png"
      width_m: 5.0000000000000003e-02
      height_m: 5.0000000000000003e-02
      radius_m: 0.
      plain: 1
   -
      id: 6
      name: wooden-block
      face: end
      file: "6-wooden-block-end.png"
      width_m: 5.0000000000000003e-02
      height_m: 1.4000000000000001e-01
      radius_m: 0.
      plain: 1
   -
      id: 6
      name: wooden-block
      face: side
      file: "6-wooden-block-side.png"
      width_m: 5.0000000000000003e-02
      height_m: 1.4000000000000001e-01
      radius_m: 0.
      plain: 1
   -
      id: 7
      name: green-bottle
      face: top
      file: "7-green-bottle-top.png"
      width_m: 6.5000000000000002e-02
      height_m: 6.5000000000000002e-02
      radius_m: 3.2500000000000001e-02
      plain: 1
   -
      id: 7
      name: green-bottle
      face: side
      file: "7-green-bottle-side.png"
      width_m: 6.5000000000000002e-02
      height_m: 2.0000000000000001e-01
      radius_m: 3.2500000000000001e-02
      plain: 1
   -
      id: 8
      name: yellow-sponge
      face: top
      file: "8-yellow-sponge-top.png"
      width_m: 4.4999999999999998e-02
      height_m: 7.0000000000000007e-02
      radius_m: 0.
      plain: 1
   -
      id: 8
      name: yellow-sponge
      face: end
      file: "8-yellow-sponge-end.png"
      width_m: 4.4999999999999998e-02
      height_m: 1.0000000000000001e-01
      radius_m: 0.
      plain: 1
   -
      id: 8
      name: yellow-sponge
      face: side
      file: "8-yellow-sponge-side.png"
      width_m: 7.0000000000000007e-02
      height_m: 1.0000000000000001e-01
      radius_m: 0.
      plain: 1
   -
      id: 9
      name: cyan-cup
      face: top
      file: "9-cyan-cup-top.png"
      width_m: 7.0000000000000007e-02
      height_m: 7.0000000000000007e-02
      radius_m: 3.5000000000000003e-02
      plain: 1
   -
      id: 9
      name: cyan-cup
      face: side
      file: "9-cyan-cup-side.png"
      width_m: 7.0000000000000007e-02
      height_m: 8.9999999999999997e-02
      radius_m: 3.5000000000000003e-02
      plain: 1
   -
      id: 10
      name: orange-can
      face: top
      file: "10-orange-can-top.png"
      width_m: 6.6000000000000003e-02
      height_m: 6.6000000000000003e-02
      radius_m: 3.3000000000000002e-02
      plain: 1
   -
      id: 10
      name: orange-can
      face: side
      file: "10-orange-can-side.png"
      width_m: 6.6000000000000003e-02
      height_m: 1.1500000000000000e-01
      radius_m: 3.3000000000000002e-02
      plain: 1
   -
      id: 11
      name: white-pill-bottle
      face: top
      file: "11-white-pill-bottle-top.png"
      width_m: 4.4999999999999998e-02
      height_m: 4.4999999999999998e-02
      radius_m: 2.2499999999999999e-02
      plain: 1
   -
      id: 11
      name: white-pill-bottle
      face: side
      file: "11-white-pill-bottle-side.png"
      width_m: 4.4999999999999998e-02
      height_m: 8.9999999999999997e-02
      radius_m: 2.2499999999999999e-02
      plain: 1
   -
      id: 12
      name: purple-box
      face: top
      file: "12-purple-box-top.png"
      width_m: 5.9999999999999998e-02
      height_m: 5.9999999999999998e-02
      radius_m: 0.
      plain: 1
   -
      id: 12
      name: purple-box
      face: end
      file: "12-purple-box-end.png"
      width_m: 5.9999999999999998e-02
      height_m: 1.4999999999999999e-01
      radius_m: 0.
      plain: 1
   -
      id: 12
      name: purple-box
      face: side
      file: "12-purple-box-side.png"
      width_m: 5.9999999999999998e-02
      height_m: 1.4999999999999999e-01
      radius_m: 0.
      plain: 1
   -
      id: 13
      name: black-remote
      face: top
      file: "13-black-remote-top.png"
      width_m: 2.5000000000000001e-02
      height_m: 5.0000000000000003e-02
      radius_m: 0.
      plain: 1
   -
      id: 13
      name: black-remote
      face: end
      file: "13-black-remote-end.png"
      width_m: 2.5000000000000001e-02
      height_m: 1.7999999999999999e-01
      radius_m: 0.
      plain: 1
   -
      id: 13
      name: black-remote
      face: side
      file: "13-black-remote-side.png"
      width_m: 5.0000000000000003e-02
      height_m: 1.7999999999999999e-01
      radius_m: 0.
      plain: 1
   -
      id: 14
      name: flower-pot
      face: top
      file: "14-flower-pot-top.png"
      width_m: 1.4000000000000001e-01
      height_m: 1.4000000000000001e-01
      radius_m: 7.0000000000000007e-02
      plain: 1
   -
      id: 14
      name: flower-pot
      face: side
      file: "14-flower-pot-side.png"
      width_m: 1.4000000000000001e-01
      height_m: 1.3000000000000000e-01
      radius_m: 7.0000000000000007e-02
      plain: 1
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
   -
      id: 19
      name: heavy-jar
      face: top
      file: "19-heavy-jar-top.png"
      width_m: 8.0000000000000002e-02
      height_m: 8.0000000000000002e-02
      radius_m: 4.0000000000000001e-02
      plain: 1
   -
      id: 19
      name: heavy-jar
      face: side
      file: "19-heavy-jar-side.png"
      width_m: 8.0000000000000002e-02
      height_m: 1.4000000000000001e-01
      radius_m: 4.0000000000000001e-02
      plain: 1
   -
      id: 20
      name: pink-soap
      face: top
      file: "20-pink-soap-top.png"
      width_m: 5.9999999999999998e-02
      height_m: 8.9999999999999997e-02
      radius_m: 0.
      plain: 1
   -
      id: 20
      name: pink-soap
      face: end
      file: "20-pink-soap-end.png"
      width_m: 5.9999999999999998e-02
      height_m: 3.5000000000000003e-02
      radius_m: 0.
      plain: 1
   -
      id: 20
      name: pink-soap
      face: side
      file: "20-pink-soap-side.png"
      width_m: 8.9999999999999997e-02
      height_m: 3.5000000000000003e-02
      radius_m: 0.
      plain: 1
reference_surface:
   file: "surface.png"
   width_m: 1.0000000000000001e-01
   height_m: 1.0000000000000001e-01
