#!/usr/bin/env python3
"""Records the detectors' test bags from the simulator into test/bags/ (or --out DIR).

Each bag is one world and one driving pattern of test_bag_driver.py, run through
launch/record_test_bag.launch on a private ROS master. Only scan, imu/data, odometry/filtered, cmd_vel and
sim/ground_truth/state are recorded (bz2): a few hundred KB per bag.

  rosrun badgr_drivers record_test_bags.py            # all bags
  rosrun badgr_drivers record_test_bags.py --only wall_urban
"""
import argparse
import os
import subprocess
import sys

import rospkg
from badgr_msgs.ports import free_port, own_master_env

# name -> (world, pattern, extra launch args)
BAGS = {
    'wall_urban': ('wall', 'wall', ['cycles:=4']),
    'urban_walk': ('urban', 'urban', ['duration_s:=45', 'seed:=1']),
    'grass_concrete': ('grass_concrete', 'grass', []),
    'tall_grass': ('tall_grass', 'tall', []),
    'thick_grass': ('thick_grass', 'thick', ['cycles:=3']),
}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--out', default=os.path.join(rospkg.RosPack().get_path('badgr_drivers'), 'test', 'bags'))
    ap.add_argument('--only', nargs='*', default=sorted(BAGS), help='bag names (default: all)')
    ap.add_argument('--rtf', default='4.0', help='real-time factor cap of the simulator')
    args = ap.parse_args()
    unknown = [n for n in args.only if n not in BAGS]
    if unknown:
        sys.exit('unknown bag names %s; known: %s' % (unknown, sorted(BAGS)))
    os.makedirs(args.out, exist_ok=True)
    for name in args.only:
        world, pattern, extra = BAGS[name]
        out = os.path.join(os.path.abspath(args.out), name + '.bag')
        port = free_port()
        cmd = ['roslaunch', '-p', str(port), 'badgr_drivers', 'record_test_bag.launch', 'world:=' + world,
               'pattern:=' + pattern, 'out:=' + out, 'rtf:=' + args.rtf] + extra
        print('recording %s: %s' % (name, ' '.join(cmd)), flush=True)
        subprocess.run(cmd, env=own_master_env(port), check=True, stdout=subprocess.DEVNULL)
        print('  -> %s (%.0f KB)' % (out, os.path.getsize(out) / 1024.0), flush=True)


if __name__ == '__main__':
    main()
