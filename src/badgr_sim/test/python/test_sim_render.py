"""render.write_pictures (what render_world writes): the map and camera PNGs of a world, their sizes."""
import cv2

from badgr_sim import render
from badgr_sim import world as W


def test_write_pictures_writes_the_map_and_the_frames_side_by_side(tmp_path):
    world = W.generate("wall", 0)                    # 12 x 12 m
    paths = render.write_pictures(world, str(tmp_path / "out"), px_per_m=5.0, frames=2, width=32, height=24,
                                  drive_s=0.1, save_yaml=True)
    names = [p.rsplit("/", 1)[1] for p in paths]
    assert names == ["map_wall_0.png", "camera_wall_0.png", "world_wall_0.yaml"]
    assert cv2.imread(paths[0]).shape == (60, 60, 3)          # 12 m x 5 px/m = 60 px each way
    assert cv2.imread(paths[1]).shape == (24, 64, 3)          # 2 frames of 32 x 24 side by side
    assert W.load(paths[2])["obstacles"] == world["obstacles"]
