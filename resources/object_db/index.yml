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
      median_bgr: [ 1.5186764526367188e+02, 1.5913888549804688e+02,
          1.1382075500488281e+02 ]
   -
      id: 1
      name: juice-box
      face: end
      image: "images/1-juice-box-end.png"
      width_m: 4.0000000000000001e-02
      height_m: 1.3000000000000000e-01
      features: 754
      median_bgr: [ 1.0797618865966797e+02, 9.6308433532714844e+01,
          1.0846521759033203e+02 ]
   -
      id: 1
      name: juice-box
      face: side
      image: "images/1-juice-box-side.png"
      width_m: 6.5000000000000002e-02
      height_m: 1.3000000000000000e-01
      features: 771
      median_bgr: [ 4.7005084991455078e+01, 4.1002521514892578e+01,
          2.6912698745727539e+01 ]
   -
      id: 2
      name: red-cube
      face: top
      image: "images/2-red-cube-top.png"
      width_m: 5.0000000000000003e-02
      height_m: 5.0000000000000003e-02
      features: 0
      median_bgr: [ 2.5388679504394531e+01, 2.5388679504394531e+01,
          2.0324497985839844e+02 ]
   -
      id: 2
      name: red-cube
      face: end
      image: "images/2-red-cube-end.png"
      width_m: 5.0000000000000003e-02
      height_m: 5.0000000000000003e-02
      features: 0
      median_bgr: [ 1.7847816467285156e+01, 1.7847816467285156e+01,
          1.7010977172851562e+02 ]
   -
      id: 2
      name: red-cube
      face: side
      image: "images/2-red-cube-side.png"
      width_m: 5.0000000000000003e-02
      height_m: 5.0000000000000003e-02
      features: 0
      median_bgr: [ 9.0056848526000977e+00, 9.0056848526000977e+00,
          9.1992477416992188e+01 ]
   -
      id: 3
      name: blue-mug
      face: top
      image: "images/3-blue-mug-top.png"
      width_m: 7.8000000000000000e-02
      height_m: 7.8000000000000000e-02
      features: 0
      median_bgr: [ 1.8893380737304688e+02, 6.5400756835937500e+01,
          2.8352512359619141e+01 ]
   -
      id: 3
      name: blue-mug
      face: side
      image: "images/3-blue-mug-side.png"
      width_m: 7.8000000000000000e-02
      height_m: 9.5000000000000001e-02
      features: 0
      median_bgr: [ 1.5393423461914062e+02, 5.2647510528564453e+01,
          2.1129877090454102e+01 ]
   -
      id: 4
      name: book
      face: top
      image: "images/4-book-top.png"
      width_m: 2.9999999999999999e-02
      height_m: 1.4999999999999999e-01
      features: 523
      median_bgr: [ 8.3786712646484375e+01, 78., 7.6786712646484375e+01 ]
   -
      id: 4
      name: book
      face: end
      image: "images/4-book-end.png"
      width_m: 2.9999999999999999e-02
      height_m: 2.0999999999999999e-01
      features: 723
      median_bgr: [ 1.0104917907714844e+02, 7.7554946899414062e+01,
          9.2804344177246094e+01 ]
   -
      id: 4
      name: book
      face: side
      image: "images/4-book-side.png"
      width_m: 1.4999999999999999e-01
      height_m: 2.0999999999999999e-01
      features: 944
      median_bgr: [ 6.1972789764404297e+01, 2.8051826477050781e+01,
          5.5149101257324219e+01 ]
   -
      id: 5
      name: cereal-box
      face: top
      image: "images/5-cereal-box-top.png"
      width_m: 1.2000000000000000e-01
      height_m: 1.9000000000000000e-01
      features: 1146
      median_bgr: [ 8.3009857177734375e+01, 1.0114089202880859e+02,
          1.4913117980957031e+02 ]
   -
      id: 5
      name: cereal-box
      face: end
      image: "images/5-cereal-box-end.png"
      width_m: 1.2000000000000000e-01
      height_m: 2.7000000000000002e-01
      features: 1814
      median_bgr: [ 1.6975833129882812e+02, 1.6572291564941406e+02,
          1.4653367614746094e+02 ]
   -
      id: 5
      name: cereal-box
      face: side
      image: "images/5-cereal-box-side.png"
      width_m: 1.9000000000000000e-01
      height_m: 2.7000000000000002e-01
      features: 1738
      median_bgr: [ 5.4582252502441406e+01, 6.4025329589843750e+01,
          4.0370147705078125e+01 ]
   -
      id: 6
      name: wooden-block
      face: top
      image: "images/6-wooden-block-top.png"
      width_m: 5.0000000000000003e-02
      height_m: 5.0000000000000003e-02
      features: 0
      median_bgr: [ 1.1184993743896484e+02, 1.5384692382812500e+02,
          2.0324371337890625e+02 ]
   -
      id: 6
      name: wooden-block
      face: end
      image: "images/6-wooden-block-end.png"
      width_m: 5.0000000000000003e-02
      height_m: 1.4000000000000001e-01
      features: 0
      median_bgr: [ 9.3143638610839844e+01, 1.2909049987792969e+02,
          1.7136410522460938e+02 ]
   -
      id: 6
      name: wooden-block
      face: side
      image: "images/6-wooden-block-side.png"
      width_m: 5.0000000000000003e-02
      height_m: 1.4000000000000001e-01
      features: 0
      median_bgr: [ 4.9005054473876953e+01, 6.8999221801757812e+01,
          9.1997329711914062e+01 ]
   -
      id: 7
      name: green-bottle
      face: top
      image: "images/7-green-bottle-top.png"
      width_m: 6.5000000000000002e-02
      height_m: 6.5000000000000002e-02
      features: 0
      median_bgr: [ 5.3023067474365234e+01, 1.3945497131347656e+02,
          2.8312078475952148e+01 ]
   -
      id: 7
      name: green-bottle
      face: side
      image: "images/7-green-bottle-side.png"
      width_m: 6.5000000000000002e-02
      height_m: 2.0000000000000001e-01
      features: 0
      median_bgr: [ 4.1605224609375000e+01, 1.1367077636718750e+02,
          2.0891279220581055e+01 ]
   -
      id: 8
      name: yellow-sponge
      face: top
      image: "images/8-yellow-sponge-top.png"
      width_m: 4.4999999999999998e-02
      height_m: 7.0000000000000007e-02
      features: 0
      median_bgr: [ 3.2113182067871094e+01, 2.1729241943359375e+02,
          2.4199018859863281e+02 ]
   -
      id: 8
      name: yellow-sponge
      face: end
      image: "images/8-yellow-sponge-end.png"
      width_m: 4.4999999999999998e-02
      height_m: 1.0000000000000001e-01
      features: 0
      median_bgr: [ 2.3150697708129883e+01, 1.8171368408203125e+02,
          2.0286247253417969e+02 ]
   -
      id: 8
      name: yellow-sponge
      face: side
      image: "images/8-yellow-sponge-side.png"
      width_m: 7.0000000000000007e-02
      height_m: 1.0000000000000001e-01
      features: 0
      median_bgr: [ 1.1003256797790527e+01, 9.7995529174804688e+01,
          1.0899555206298828e+02 ]
   -
      id: 9
      name: cyan-cup
      face: top
      image: "images/9-cyan-cup-top.png"
      width_m: 7.0000000000000007e-02
      height_m: 7.0000000000000007e-02
      features: 0
      median_bgr: [ 2.0125022888183594e+02, 1.8894134521484375e+02,
          2.8352779388427734e+01 ]
   -
      id: 9
      name: cyan-cup
      face: side
      image: "images/9-cyan-cup-side.png"
      width_m: 7.0000000000000007e-02
      height_m: 8.9999999999999997e-02
      features: 0
      median_bgr: [ 1.6299131774902344e+02, 1.5628030395507812e+02,
          2.1547889709472656e+01 ]
   -
      id: 10
      name: orange-can
      face: top
      image: "images/10-orange-can-top.png"
      width_m: 6.6000000000000003e-02
      height_m: 6.6000000000000003e-02
      features: 0
      median_bgr: [ 1.6029973983764648e+01, 1.1483678436279297e+02,
          2.3819335937500000e+02 ]
   -
      id: 10
      name: orange-can
      face: side
      image: "images/10-orange-can-side.png"
      width_m: 6.6000000000000003e-02
      height_m: 1.1500000000000000e-01
      features: 0
      median_bgr: [ 1.0706443786621094e+01, 9.3537643432617188e+01,
          1.8956349182128906e+02 ]
   -
      id: 11
      name: white-pill-bottle
      face: top
      image: "images/11-white-pill-bottle-top.png"
      width_m: 4.4999999999999998e-02
      height_m: 4.4999999999999998e-02
      features: 0
      median_bgr: [ 2.2582795715332031e+02, 2.3076652526855469e+02,
          2.3076652526855469e+02 ]
   -
      id: 11
      name: white-pill-bottle
      face: side
      image: "images/11-white-pill-bottle-side.png"
      width_m: 4.4999999999999998e-02
      height_m: 8.9999999999999997e-02
      features: 0
      median_bgr: [ 1.8051036071777344e+02, 1.8413208007812500e+02,
          1.8384042358398438e+02 ]
   -
      id: 12
      name: purple-box
      face: top
      image: "images/12-purple-box-top.png"
      width_m: 5.9999999999999998e-02
      height_m: 5.9999999999999998e-02
      features: 0
      median_bgr: [ 1.6617448425292969e+02, 4.2668117523193359e+01,
          1.2912527465820312e+02 ]
   -
      id: 12
      name: purple-box
      face: end
      image: "images/12-purple-box-end.png"
      width_m: 5.9999999999999998e-02
      height_m: 1.4999999999999999e-01
      features: 0
      median_bgr: [ 1.3955725097656250e+02, 3.3835605621337891e+01,
          1.0785075378417969e+02 ]
   -
      id: 12
      name: purple-box
      face: side
      image: "images/12-purple-box-side.png"
      width_m: 5.9999999999999998e-02
      height_m: 1.4999999999999999e-01
      features: 0
      median_bgr: [ 7.4998275756835938e+01, 1.7004898071289062e+01,
          5.7003650665283203e+01 ]
   -
      id: 13
      name: black-remote
      face: top
      image: "images/13-black-remote-top.png"
      width_m: 2.5000000000000001e-02
      height_m: 5.0000000000000003e-02
      features: 0
      median_bgr: [ 2.5282196044921875e+01, 2.2831460952758789e+01,
          2.2831460952758789e+01 ]
   -
      id: 13
      name: black-remote
      face: end
      image: "images/13-black-remote-end.png"
      width_m: 2.5000000000000001e-02
      height_m: 1.7999999999999999e-01
      features: 0
      median_bgr: [ 1.7442560195922852e+01, 1.5330062866210938e+01,
          1.5330062866210938e+01 ]
   -
      id: 13
      name: black-remote
      face: side
      image: "images/13-black-remote-side.png"
      width_m: 5.0000000000000003e-02
      height_m: 1.7999999999999999e-01
      features: 0
      median_bgr: [ 8.0053710937500000e+00, 7.0053715705871582e+00,
          7.0053715705871582e+00 ]
   -
      id: 14
      name: flower-pot
      face: top
      image: "images/14-flower-pot-top.png"
      width_m: 1.4000000000000001e-01
      height_m: 1.4000000000000001e-01
      features: 0
      median_bgr: [ 5.3054733276367188e+01, 7.7773277282714844e+01,
          1.7654370117187500e+02 ]
   -
      id: 14
      name: flower-pot
      face: side
      image: "images/14-flower-pot-side.png"
      width_m: 1.4000000000000001e-01
      height_m: 1.3000000000000000e-01
      features: 0
      median_bgr: [ 4.3135295867919922e+01, 6.3909275054931641e+01,
          1.4702426147460938e+02 ]
   -
      id: 15
      name: shoe-box
      face: top
      image: "images/15-shoe-box-top.png"
      width_m: 1.7999999999999999e-01
      height_m: 2.9999999999999999e-01
      features: 2332
      median_bgr: [ 1.5966313171386719e+02, 1.5385714721679688e+02,
          1.5959056091308594e+02 ]
   -
      id: 15
      name: shoe-box
      face: end
      image: "images/15-shoe-box-end.png"
      width_m: 1.7999999999999999e-01
      height_m: 1.1000000000000000e-01
      features: 1255
      median_bgr: [ 8.4465034484863281e+01, 2.4935607910156250e+01,
          2.0790538787841797e+01 ]
   -
      id: 15
      name: shoe-box
      face: side
      image: "images/15-shoe-box-side.png"
      width_m: 2.9999999999999999e-01
      height_m: 1.1000000000000000e-01
      features: 1943
      median_bgr: [ 8.6507667541503906e+01, 8.7507919311523438e+01,
          1.0450150299072266e+02 ]
   -
      id: 16
      name: cracker-box
      face: top
      image: "images/16-cracker-box-top.png"
      width_m: 5.9999999999999998e-02
      height_m: 1.6000000000000000e-01
      features: 953
      median_bgr: [ 1.7856031799316406e+02, 1.8179507446289062e+02,
          1.4889999389648438e+02 ]
   -
      id: 16
      name: cracker-box
      face: end
      image: "images/16-cracker-box-end.png"
      width_m: 5.9999999999999998e-02
      height_m: 2.0999999999999999e-01
      features: 1092
      median_bgr: [ 1.5553875732421875e+02, 1.2743022918701172e+02,
          1.4177272033691406e+02 ]
   -
      id: 16
      name: cracker-box
      face: side
      image: "images/16-cracker-box-side.png"
      width_m: 1.6000000000000000e-01
      height_m: 2.0999999999999999e-01
      features: 1176
      median_bgr: [ 4.8732574462890625e+01, 5.8814380645751953e+01,
          3.1244501113891602e+01 ]
   -
      id: 17
      name: spice-jar
      face: label
      image: "images/17-spice-jar-label.png"
      width_m: 1.5707963267948966e-01
      height_m: 1.0000000000000001e-01
      features: 2898
      median_bgr: [ 8.7945312500000000e+01, 8.4636032104492188e+01,
          1.5788273620605469e+02 ]
   -
      id: 18
      name: tea-tin
      face: label
      image: "images/18-tea-tin-label.png"
      width_m: 2.3561944901923448e-01
      height_m: 1.2000000000000000e-01
      features: 3612
      median_bgr: [ 1.7781111145019531e+02, 1.7313265991210938e+02,
          2.1851388549804688e+02 ]
   -
      id: 19
      name: heavy-jar
      face: top
      image: "images/19-heavy-jar-top.png"
      width_m: 8.0000000000000002e-02
      height_m: 8.0000000000000002e-02
      features: 0
      median_bgr: [ 1.6418859863281250e+02, 1.5185205078125000e+02,
          1.5185205078125000e+02 ]
   -
      id: 19
      name: heavy-jar
      face: side
      image: "images/19-heavy-jar-side.png"
      width_m: 8.0000000000000002e-02
      height_m: 1.4000000000000001e-01
      features: 0
      median_bgr: [ 1.3573554992675781e+02, 1.2539241790771484e+02,
          1.2544778442382812e+02 ]
   -
      id: 20
      name: pink-soap
      face: top
      image: "images/20-pink-soap-top.png"
      width_m: 5.9999999999999998e-02
      height_m: 8.9999999999999997e-02
      features: 0
      median_bgr: [ 1.8028121948242188e+02, 1.4323408508300781e+02,
          2.4189378356933594e+02 ]
   -
      id: 20
      name: pink-soap
      face: end
      image: "images/20-pink-soap-end.png"
      width_m: 5.9999999999999998e-02
      height_m: 3.5000000000000003e-02
      features: 0
      median_bgr: [ 1.4827127075195312e+02, 1.1671942901611328e+02,
          2.0118804931640625e+02 ]
   -
      id: 20
      name: pink-soap
      face: side
      image: "images/20-pink-soap-side.png"
      width_m: 8.9999999999999997e-02
      height_m: 3.5000000000000003e-02
      features: 0
      median_bgr: [ 7.9992858886718750e+01, 6.3002326965332031e+01,
          1.0899324798583984e+02 ]
reference_surface:
   image: "images/surface.png"
   median_bgr: [ 203., 210., 210. ]
