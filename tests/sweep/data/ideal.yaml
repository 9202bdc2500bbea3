# The ideal pusher of problems/roll-ideal.yaml, kept here so that the bad-sweep messages' line numbers stay put.
name: ideal
robot:
  radius: 0.4
  mass: 25.0
  inertia: 1.6
task:
  type: roll
  distance: 1.0
model: ideal-push
limits:
  max_force: 10.0
horizon: 4.0
transcription:
  intervals: 20
