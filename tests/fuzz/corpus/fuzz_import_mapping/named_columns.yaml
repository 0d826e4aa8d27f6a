source: {header: true}
time: {column: stamp_ms, scale: 0.001, start_at_zero: true}
columns:
  pos_x: {column: xX, scale: 0.001}
  pos_y: {column: xY, scale: 0.001}
  pos_z: {column: 6, scale: 0.001}  # by index: xZ
  vel_x: {column: vX, scale: 0.001}
  vel_y: {column: vY, scale: 0.001}
  vel_z: {column: vZ, scale: 0.001}
  xd1_x: {column: aX, scale: 0.001}
  xd1_y: {column: aY, scale: 0.001}
  xd1_z: {column: aZ, scale: 0.001}
  xd2_x: {column: bX, scale: 0.001}
  xd2_y: {column: bY, scale: 0.001}
  xd2_z: {column: bZ, scale: 0.001}
  command: {column: cmd}
  mode: {column: truth}
