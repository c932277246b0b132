# tweezers-frame-grabber: a camera, a video or an image sequence -> camera/frame
# (services/frame_grabber/README.md). Unknown keys are refused.
source:
  type: images           # camera | video | images
  # camera: an index ("0") or a device path (/dev/video0); video: a file; images: a
  # folder or a glob ("frames/*.png"). Files are relative to this file's folder.
  location: ../../tests/tracker/data
  loop: true             # video / images: start over at the end
roi:                     # crop (source pixels); width/height 0 = to the image's edge
  x: 0
  y: 0
  width: 0
  height: 0
rate_hz: 1000            # publication rate; 0 = as fast as the source delivers
exposure_us: 0           # reported in Frame.exposure_us (0 = unknown)
stop_at_end: true        # exit when a video or a sequence without loop ends
# The camera/frame deadline comes from every node's --camera-rate (runtime),
# not from here: give the grabber and the tracker the same --camera-rate as rate_hz.
