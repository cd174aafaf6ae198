objects:
  - name: table
    type: box
    size: [1.0, 0.6, 0.05]
    pose: {position: [0.5, 0, -0.03], rpy: [0, 0, 0.3]}
  - name: post
    type: cylinder
    radius: 0.05
    length: 1.2
    frame: world
  - name: ball
    type: sphere
    radius: .1
    pose: {position: [0, 0.5, 0.5], orientation: [0, 0, 0, 1]}
  - name: cube
    type: mesh
    filename: meshes/unit_cube.stl
    scale: 0.2
  - name: robot
    type: urdf
    filename: nested_boxes.urdf
