# Camera PC of a three-machine cell: the camera and the image processing.
#   tweezers-launch config/launch/hosts/camera_pc.yaml --domain 0
domain: 0
qos: ../../qos/tweezers.xml
grace_period_s: 3
processes:
  - name: frame_grabber
    executable: tweezers-frame-grabber
    config: ../../services/frame_grabber.yaml
    required: true
  - name: tracker
    executable: tweezers-tracker
    config: ../../services/tracker.yaml
    restart: on-failure
    max_restarts: 10
    restart_backoff_s: 0.2
