# Prometheus for one tweezers cell (or several: one job entry per cell's monitor).
# The monitor runs on the camera PC (config/launch/hosts/camera_pc.yaml: it reads every
# frame by loan there) and serves /metrics beside the dashboard on --http-port. It binds
# 127.0.0.1 by default: for a Prometheus on another host give it
#   tweezers-monitor --http-port 9464 --http-bind <the camera PC's cell address>
# Check this file with: promtool check config config/prometheus/prometheus.yml
global:
  # The monitor renders its figures once per report period (report_period_s: 1 s), so a
  # scrape every 5 s loses nothing of the counters and histograms (they are totals).
  scrape_interval: 5s
  scrape_timeout: 4s
  evaluation_interval: 15s

scrape_configs:
  - job_name: tweezers-monitor
    metrics_path: /metrics
    static_configs:
      # One entry per cell: the camera PC that runs that cell's monitor.
      - targets: ["camera-pc.cell-a.example:9464"]
        labels:
          cell: cell-a
          host: camera-pc
      # - targets: ["camera-pc.cell-b.example:9464"]
      #   labels:
      #     cell: cell-b
      #     host: camera-pc

  # The monitor on a simulated cell on this machine (tweezers-launch config/launch/sim.yaml
  # --set monitor.arg=--http-port --set monitor.arg=9464).
  - job_name: tweezers-sim
    metrics_path: /metrics
    static_configs:
      - targets: ["127.0.0.1:9464"]
        labels:
          cell: sim
          host: localhost

  # Each host's own load, where prometheus-node-exporter runs (Debian package of that
  # name, port 9100): the CPU a cell's processes leave, beside their deadline misses.
  - job_name: node
    static_configs:
      - targets:
          - "camera-pc.cell-a.example:9100"
          - "control-pc.cell-a.example:9100"
          - "actuator-pc.cell-a.example:9100"
        labels:
          cell: cell-a
