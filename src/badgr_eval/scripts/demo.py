#!/usr/bin/env python3
"""Headless navigation demo: the simulated Jackal drives to a GPS goal with the BADGR planner.

    demo.py [--world urban] [--seed 0] [--policy auto|badgr|lidar|naive] [--goal-x 8 --goal-y -14.5]
            [--timeout 120] [--rtf 2] [--out demo_out]

Starts `roslaunch badgr navigate.launch` on a free port, prints progress (true and GPS distance to the
goal) every few seconds of sim time, ends with the outcome (goal reached / collision / timeout) and writes
<out>/demo_<world>_<policy>.png: the world from above (badgr_sim's map), the driven path, collisions and
the goal. policy auto = badgr if the default model exists, else the LIDAR baseline (said so on screen).
"""
import argparse
import math
import os
import subprocess
import sys
import time

import rospkg


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--world', default='urban')
    ap.add_argument('--seed', type=int, default=0)
    ap.add_argument('--policy', default='auto', choices=['auto', 'badgr', 'lidar', 'naive'])
    ap.add_argument('--start', default='-8,-13.8,0', help='start pose x,y,yaw in the world frame [m, m, rad] '
                    '(urban seed 0: on the southern road, past the thin wall that crosses it near the '
                    'world start)')
    ap.add_argument('--goal-x', type=float, default=8.0, help='goal in the world frame [m] (urban seed 0: '
                    '16 m east of the start along the road)')
    ap.add_argument('--goal-y', type=float, default=-14.5)
    ap.add_argument('--timeout', type=float, default=120.0, help='sim time limit [s]')
    ap.add_argument('--rtf', type=float, default=2.0,
                    help='cap on the real-time factor (2: the H 12 planner keeps its 4 Hz on 2 cores)')
    ap.add_argument('--out', default='demo_out')
    args = ap.parse_args(argv)

    model = os.path.join(rospkg.RosPack().get_path('badgr_planner'), 'models', 'default', 'model.pt')
    policy = args.policy
    if policy == 'auto':
        policy = 'badgr' if os.path.exists(model) else 'lidar'
        if policy == 'lidar':
            print('demo: no trained default model at %s; using the LIDAR baseline policy' % model)
    from badgr_sim import world as W
    from badgr_sim.geo import LocalTangentPlane
    world = W.from_spec(args.world, seed=args.seed)
    origin = LocalTangentPlane(37.915021, -122.334439)  # the sim's default GPS origin (sim.launch)
    lat, lon, _ = origin.to_geodetic(args.goal_x, args.goal_y)
    from badgr_eval.procs import interrupt_group
    from badgr_msgs.ports import free_port, own_master_env
    port = free_port()
    env = own_master_env(port)
    os.environ['ROS_MASTER_URI'] = env['ROS_MASTER_URI']   # this process's own node talks to it too
    cmd = ['roslaunch', '-p', str(port), 'badgr', 'navigate.launch', 'world:=%s' % args.world,
           'seed:=%d' % args.seed, 'policy:=%s' % policy, 'goal:=%.9f,%.9f' % (lat, lon),
           'rtf:=%g' % args.rtf, 'detectors:=false', 'output:=log', 'start:=%s' % args.start]
    print('demo: %s' % ' '.join(cmd))
    launch = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                              start_new_session=True)
    try:
        return run(args, world, policy, launch)
    finally:
        interrupt_group(launch, sigint_wait_s=20.0)


def run(args, world, policy, launch):
    import rospy
    from badgr_msgs.msg import Plan, SimGroundTruth
    rospy.init_node('badgr_demo', anonymous=True, disable_signals=True)
    st = {'path': [], 'collisions': [], 'plan': None, 'reached': False, 'in_contact': False, 't': 0.0}

    def gt(m):
        p = (m.pose.position.x, m.pose.position.y)
        st['t'] = m.header.stamp.to_sec()
        if not st['path'] or math.hypot(p[0] - st['path'][-1][0], p[1] - st['path'][-1][1]) > 0.05:
            st['path'].append(p)
        if m.in_contact and not st['in_contact']:
            st['collisions'].append(p)
        st['in_contact'] = m.in_contact

    def plan(m):
        st['plan'] = m
        st['reached'] = st['reached'] or m.goal_reached
    rospy.Subscriber('sim/ground_truth/state', SimGroundTruth, gt)
    rospy.Subscriber('planner/plan', Plan, plan)
    wall_limit = time.time() + 60 + 4 * args.timeout
    next_print, outcome = 0.0, None
    while outcome is None:
        time.sleep(0.2)
        if launch.poll() is not None:
            outcome = 'launch ended (exit %d): see the ROS logs' % launch.returncode
        elif st['reached']:
            outcome = 'goal reached'
        elif st['t'] > args.timeout:
            outcome = 'timeout after %.0f s of sim time' % args.timeout
        elif time.time() > wall_limit:
            outcome = 'wall-clock limit: the simulation ran too slowly'
        if st['path'] and st['t'] >= next_print:
            x, y = st['path'][-1]
            p = st['plan']
            print('demo: t %5.1f s  pos (%6.2f, %6.2f)  goal distance %5.2f m (GPS %s)  collisions %d' % (
                st['t'], x, y, math.hypot(args.goal_x - x, args.goal_y - y),
                '%.2f m' % p.goal_distance_m if p else 'n/a', len(st['collisions'])))
            next_print = st['t'] + 5.0
    length = sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(st['path'], st['path'][1:]))
    final = st['path'][-1] if st['path'] else (float('nan'), float('nan'))
    print('demo: outcome: %s; policy %s; %.1f s sim time; path %.1f m; collisions %d; final distance %.2f m'
          % (outcome, policy, st['t'], length, len(st['collisions']),
             math.hypot(args.goal_x - final[0], args.goal_y - final[1])))
    png = draw(args, world, policy, st)
    print('demo: wrote %s' % png)
    return 0 if outcome == 'goal reached' else 1


def draw(args, world, policy, st):
    from badgr_sim import glsetup
    glsetup.choose_backend()
    import cv2
    from badgr_sim import render
    ppm = 12.0
    img = render.top_down_map(world, px_per_m=ppm)
    sx, sy = world['size_m']

    def px(x, y):
        return int(round((x + sx / 2) * ppm)), int(round((sy / 2 - y) * ppm))
    for a, b in zip(st['path'], st['path'][1:]):
        cv2.line(img, px(*a), px(*b), (20, 60, 230), 2)
    for c in st['collisions']:
        cv2.drawMarker(img, px(*c), (230, 0, 0), cv2.MARKER_TILTED_CROSS, 14, 2)
    cv2.circle(img, px(args.goal_x, args.goal_y), int(2.0 * ppm), (240, 160, 0), 2)  # the 2 m goal radius
    cv2.drawMarker(img, px(args.goal_x, args.goal_y), (240, 160, 0), cv2.MARKER_STAR, 16, 2)
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, 'demo_%s_%s.png' % (args.world, policy))
    cv2.imwrite(path, cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
    return path


if __name__ == '__main__':
    sys.exit(main())
