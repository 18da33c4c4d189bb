#!/usr/bin/env python3
"""Derive the section 6.1 stairs scenarios (scenarios/talos_stairs.yaml, scenarios/coman_stairs.yaml).

A biped climbs three steps (step 1 flat, steps 2 and 3 one tile per foot, each tile banked
0.25 rad about x) on 18 stances, with hand contacts on small hand-hold blocks.

Every contact is placed from a posture that passed every check: the script runs
`nspg run` on the stances built so far (seed 1) and places the next contact from the last
posture found:
  * the start posture is the robot's reference legs with both arms in a pre-grasp pose
    (solved here by a small least-squares IK on the URDF's kinematics, checked by `nspg check`);
  * a hand hold is a box placed `shift` metres ahead of the hand frame of the previous
    posture, along the hand's approach axis, with the hand frame's orientation, so the
    contact only translates the hand;
  * the re-grasp hold is where the first hold would be after the pelvis displacement since
    it was taken, oriented as the hand frame of `nspg project` onto that stance.
Finally the whole sequence is run for seeds 1-10 and the measured success goes into the
description.

Usage: .venv/bin/python scripts/derive_stairs.py [talos|coman]...   (default: both)
Needs only the project's venv (numpy, scipy, PyYAML) and build/nspg.
"""
import json
import os
import statistics
import struct
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import numpy as np
import yaml
from scipy.optimize import least_squares

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
NSPG = os.path.join(ROOT, 'build', 'nspg')
TMP = tempfile.mkdtemp(prefix='derive_stairs_')


# ----------------------------------------------------------------------------- maths
def axang(a, t):
    a = np.asarray(a, float)
    n = np.linalg.norm(a)
    if n < 1e-12:
        return np.eye(3)
    a = a / n
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(t) * K + (1 - np.cos(t)) * K @ K


def rpy2R(r, p, y):
    return axang([0, 0, 1], y) @ axang([0, 1, 0], p) @ axang([1, 0, 0], r)


def quat2R(q):
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def R2quat(R):
    R = np.asarray(R)
    t = np.trace(R)
    if t > 0:
        s = np.sqrt(t + 1) * 2
        q = [(R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s, s / 4]
    else:
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = np.sqrt(1 + R[i, i] - R[j, j] - R[k, k]) * 2
        q = [0.0] * 4
        q[i] = s / 4
        q[j] = (R[j, i] + R[i, j]) / s
        q[k] = (R[k, i] + R[i, k]) / s
        q[3] = (R[k, j] - R[j, k]) / s
    q = np.array(q) / np.linalg.norm(q)
    if q[3] < 0:
        q = -q
    return [round(float(v), 9) for v in q]


def logR(R):
    c = np.clip((np.trace(R) - 1) / 2, -1, 1)
    th = np.arccos(c)
    if th < 1e-9:
        return np.zeros(3)
    return th / (2 * np.sin(th)) * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])


def T(R, p):
    M = np.eye(4)
    M[:3, :3] = R
    M[:3, 3] = p
    return M


def rnd(v, n=6):
    return [round(float(x), n) for x in v]


# ----------------------------------------------------------------------------- URDF kinematics
class Kinematics:
    """Forward kinematics of a URDF (revolute/fixed/floating joints), q in Pinocchio's order."""

    def __init__(self, info):
        self.info = info
        root = ET.parse(info['urdf']).getroot()
        self.children = {}
        parents = set()
        for j in root.findall('joint'):
            self.children.setdefault(j.find('parent').get('link'), []).append(j)
            parents.add(j.find('child').get('link'))
        self.root = [l.get('name') for l in root.findall('link') if l.get('name') not in parents][0]
        self.names = info['joint_names'][1:]
        self.nj = len(self.names)
        self.lo = np.array([-1e9 if v is None else v for v in info['lower_position_limits']])
        self.hi = np.array([1e9 if v is None else v for v in info['upper_position_limits']])

    @staticmethod
    def _origin(e):
        o = e.find('origin')
        if o is None:
            return np.eye(4)
        xyz = [float(v) for v in o.get('xyz', '0 0 0').split()]
        rpy = [float(v) for v in o.get('rpy', '0 0 0').split()]
        return T(rpy2R(*rpy), xyz)

    def fk(self, q):
        vals = dict(zip(self.names, q[7:]))
        Tb = T(quat2R(q[3:7]), q[:3])
        out = {}
        stack = [(self.root, Tb if self.info['root_joint'] == 'freeflyer' else np.eye(4))]
        while stack:
            link, M = stack.pop()
            out[link] = M
            for j in self.children.get(link, []):
                t = j.get('type')
                if t == 'floating':
                    Mj = Tb
                else:
                    Mj = M @ self._origin(j)
                    if t in ('revolute', 'continuous'):
                        ax = j.find('axis')
                        ax = [float(v) for v in ax.get('xyz').split()] if ax is not None else [1, 0, 0]
                        Mj = Mj @ T(axang(ax, vals.get(j.get('name'), 0.0)), [0, 0, 0])
                stack.append((j.find('child').get('link'), Mj))
        return out

    def arm_ik(self, q0, joints, frame, p, axis=None, R=None):
        """Least-squares IK moving only `joints` (within limits): frame origin at p and either
        the frame's z (axis=('z', v)) / y axis aligned with world v, or its full rotation R."""
        idx = [7 + self.names.index(n) for n in joints]
        lo = self.lo[idx] - q0[idx]
        hi = self.hi[idx] - q0[idx]

        def qof(x):
            q = q0.copy()
            q[idx] += x
            return q

        def res(x):
            M = self.fk(qof(x))[frame]
            e = [np.asarray(p) - M[:3, 3]]
            if axis is not None:
                a = {'x': 0, 'y': 1, 'z': 2}[axis[0]]
                e.append(0.5 * np.cross(M[:3, a], axis[1]))
            if R is not None:
                e.append(0.5 * logR(np.asarray(R) @ M[:3, :3].T))
            return np.concatenate(e + [1e-3 * x])

        sol = least_squares(res, np.zeros(len(idx)), bounds=(np.minimum(lo, -1e-9), np.maximum(hi, 1e-9)),
                            method='trf', max_nfev=400, diff_step=1e-7)
        q = qof(sol.x)
        return q, float(np.linalg.norm(res(sol.x)[:-len(idx)]))


# ----------------------------------------------------------------------------- nspg CLI
def cli(args, prob=None):
    fn = None
    if prob is not None:
        fd, fn = tempfile.mkstemp(suffix='.yaml', dir=TMP)
        os.close(fd)
        with open(fn, 'w') as f:
            yaml.safe_dump(prob, f, default_flow_style=None)
        args = [args[0], fn] + list(args[1:])
    p = subprocess.run([NSPG] + list(args), capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError('nspg %s failed: %s' % (' '.join(args), p.stderr))
    return p.stdout


def run_scenario(text, extra=()):
    fn = os.path.join(TMP, 'scenario.yaml')
    with open(fn, 'w') as f:
        f.write(text)
    out = os.path.join(TMP, 'out')
    cli(['run', fn, '--out', out, '--quiet'] + list(extra))
    with open(os.path.join(out, 'result.json')) as f:
        return json.load(f)


# ----------------------------------------------------------------------------- scene
def box(name, centre, size, R=np.eye(3)):
    return {'name': name, 'type': 'box', 'position': rnd(centre), 'quaternion': R2quat(R), 'size': rnd(size)}


class Stairs:
    """Floor, step 1 (flat box) and steps 2, 3 made of one banked tile per foot (boxes down to
    below the floor). Tiles are banked as a ridge: the left tile rotated -tilt about x, the
    right one +tilt, so each sole's normal leans outwards."""

    def __init__(self, x0, tread, rise, tilt, foot_y, bank='ridge', tile_width=0.2, width=0.8):
        self.x0, self.tread, self.rise, self.fy = x0, tread, rise, foot_y
        self.env = [{'name': 'floor', 'type': 'halfspace'}]
        self.env.append(box('step1', [x0 + tread / 2, 0, rise / 2], [tread, width, rise]))
        self.tiles = {}
        for k in (2, 3):
            h = k * rise
            xa = x0 + (k - 1) * tread
            for side, sg in (('left', 1), ('right', -1)):
                R = axang([1, 0, 0], -sg * tilt if bank == 'ridge' else tilt)
                top = np.array([xa + tread / 2, sg * tile_width / 2, h])   # tile top-face centre
                depth = h + 0.15
                self.env.append(box('step%d_%s' % (k, side), top - R[:, 2] * depth / 2,
                                    [tread, tile_width, depth], R))
                self.tiles[(k, side)] = (top, R)

    def foot(self, k, side, frame):
        """Sole contact on step k (0: floor) at the tread's centre, |y| = foot_y."""
        sg = 1 if side == 'left' else -1
        if k == 0:
            p, R = np.array([0.0, sg * self.fy, 0.0]), np.eye(3)
        elif k == 1:
            p, R = np.array([self.x0 + self.tread / 2, sg * self.fy, self.rise]), np.eye(3)
        else:
            top, R = self.tiles[(k, side)]
            ly = (sg * self.fy - top[1]) / R[1, 1]
            p = top + R @ np.array([0.0, ly, 0.0])
        return {'frame': frame, 'type': 'surface', 'position': rnd(p), 'quaternion': R2quat(R),
                'friction': 0.8, 'half_size': [0.1, 0.05]}


# ----------------------------------------------------------------------------- robots
ROBOTS = {
    'talos': dict(
        robot='talos', robot_file='talos', info_args=['talos'],
        soles=('left_sole_link', 'right_sole_link'), foot_y=0.09,
        hands=('gripper_left_fingertip_3_link', 'gripper_right_fingertip_3_link'),
        arms=(['arm_left_%d_joint' % i for i in range(1, 8)], ['arm_right_%d_joint' % i for i in range(1, 8)]),
        # pre-grasp: the single finger's fingertip frame at this point (feet frame), its y axis up
        pregrasp=(0.3, 0.3, 0.9), pregrasp_axis='y', mirror_axis=0, sole_x=0.009,
        # hand-hold bar in the fingertip frame: x [-.05,.05] (along the bar), y [-.04,0] (the
        # contact on its top face y = 0), z [-.02,.005]: between the single finger and the two
        # fingers of the open gripper
        hold_centre=(0, -0.02, -0.0075), hold_size=(0.1, 0.04, 0.025), hold_normal='y',
        approach=(0, 0, -1), shift=0.08, tread=0.28, rise=0.15, bank='ridge'),
    'coman': dict(
        robot='cogimon', info_args=['cogimon'],
        soles=('l_sole', 'r_sole'), foot_y=0.103,
        hands=('l_ball_tip', 'r_ball_tip'),
        arms=(['LShSag', 'LShLat', 'LShYaw', 'LElbj', 'LForearmPlate', 'LWrj1', 'LWrj2'],
              ['RShSag', 'RShLat', 'RShYaw', 'RElbj', 'RForearmPlate', 'RWrj1', 'RWrj2']),
        # pre-grasp: ball tip here, its z axis (the ball face's normal) up
        pregrasp=(0.2, 0.3, 0.9), pregrasp_axis='z', mirror_axis=None, sole_x=0.088,
        # hand-hold block in the ball-tip frame: 6 x 6 x 4 cm under the ball face
        hold_centre=(0, 0, -0.02), hold_size=(0.06, 0.06, 0.04), hold_normal='z',
        approach=(0, 0, -1), shift=0.05, tread=0.28, rise=0.15, bank='same'),
}


def robot_info(cfg):
    return json.loads(cli(['robot', 'info'] + cfg['info_args'] + ['--json']))


def start_posture(cfg, kin, info, feet):
    """Reference legs (soles at x = 0) with both arms in the pre-grasp pose, checked by nspg check."""
    q = np.array(info['reference_postures'][0]['q'], float)
    if cfg['robot'] == 'talos':
        q[0] += cfg['sole_x']
    else:
        q[0], q[2] = cfg['sole_x'], 0.958562088
    robot = cfg['robot'] if isinstance(cfg['robot'], str) else {
        'urdf': info['urdf'], 'srdf': info['srdf'], 'package_dirs': info['package_dirs']}
    prob = {'robot': robot, 'q': [float(v) for v in q], 'stance': feet,
            'environment': [{'name': 'floor', 'type': 'halfspace'}]}
    q = np.array(json.loads(cli(['project', '--json'], prob))['q'])
    x, y, z = cfg['pregrasp']
    up = np.array([0.0, 0.0, 1.0])
    q, eL = kin.arm_ik(q, cfg['arms'][0], cfg['hands'][0], [x, y, z], axis=(cfg['pregrasp_axis'], up))
    if cfg['mirror_axis'] is None:
        q, eR = kin.arm_ik(q, cfg['arms'][1], cfg['hands'][1], [x, -y, z], axis=(cfg['pregrasp_axis'], up))
    else:   # the left hand's mirror image, made right-handed by flipping one axis
        RR = np.diag([1, -1, 1]) @ kin.fk(q)[cfg['hands'][0]][:3, :3]
        RR[:, cfg['mirror_axis']] *= -1
        q, eR = kin.arm_ik(q, cfg['arms'][1], cfg['hands'][1], [x, -y, z], R=RR)
    assert max(eL, eR) < 1e-4, (eL, eR)
    prob['q'] = [float(v) for v in q]
    c = json.loads(cli(['check', '--json'], prob))
    assert c['feasible'] and c['stable'], c['reasons']
    return q, robot


def hold_and_contact(cfg, name, frame, M):
    """A hold box at `shift` ahead of the hand frame pose M; the contact at its face, normal
    the hold's face normal (the frame's y or z axis)."""
    R = M[:3, :3]
    p = M[:3, 3] + R @ (cfg['shift'] * np.array(cfg['approach']))
    return hold_at(cfg, name, frame, R, p)


def hold_at(cfg, name, frame, R, p):
    b = box(name, p + R @ np.array(cfg['hold_centre']), cfg['hold_size'], R)
    Rc = np.column_stack([R[:, 2], R[:, 0], R[:, 1]]) if cfg['hold_normal'] == 'y' else R
    c = {'frame': frame, 'type': 'point', 'position': rnd(p), 'quaternion': R2quat(Rc), 'friction': 0.8}
    return b, c


# ----------------------------------------------------------------------------- YAML
def fmt(v):
    s = yaml.safe_dump(v, default_flow_style=True, width=100000, sort_keys=False).strip()
    return s[:-3].strip() if s.endswith('...') else s


def scenario_text(name, description, robot, start, env, stances, notes, header):
    out = [header, 'name: %s' % name, 'description: >-']
    words, line = description.split(), '  '
    for w in words:
        if len(line) + len(w) > 100:
            out.append(line.rstrip())
            line = '  '
        line += w + ' '
    out.append(line.rstrip())
    if isinstance(robot, str):
        out.append('robot: %s' % robot)
    else:
        out += ['robot:'] + ['  %s: %s' % (k, fmt(v)) for k, v in robot.items()]
    out.append('start: [' + ', '.join(repr(round(float(v), 9)) for v in start) + ']')
    out.append('environment:')
    out += ['  - ' + fmt(e) for e in env]
    out.append('stances:')
    for i, (s, n) in enumerate(zip(stances, notes)):
        out.append('  # %d: %s' % (i + 1, n))
        first = True
        for c in s:
            out.append(('  - - ' if first else '    - ') + fmt(c))
            first = False
    out += ['parameters: {dt: 0.005, reset_every: 10, timeout: 0.5}', 'seed: 1', 'repetitions: 1', '']
    return '\n'.join(out)


# ----------------------------------------------------------------------------- derivation
def derive(key):
    cfg = dict(ROBOTS[key])
    for kv in os.environ.get('STAIRS_OVERRIDE', '').split():
        k, v = kv.split('=')
        cfg[k] = type(cfg[k])(v) if not isinstance(cfg[k], str) else v
    info = robot_info(cfg)
    kin = Kinematics(info)
    st = Stairs(x0=0.22, tread=cfg['tread'], rise=cfg['rise'], tilt=0.25, foot_y=cfg['foot_y'], bank=cfg['bank'])
    LF, RF = cfg['soles']
    HLf, HRf = cfg['hands']

    def F(k, side):
        return st.foot(k, side, LF if side == 'left' else RF)

    qstart, robot_abs = start_posture(cfg, kin, info, [F(0, 'left'), F(0, 'right')])
    env = list(st.env)
    name = '%s_stairs' % key
    header = '# Section 6.1 of Rossini et al. 2021: %s climbs three steps (the last two banked) on 18 stances.\n' % (
        'Talos' if key == 'talos' else 'COMAN+')
    robot_out = cfg['robot']

    def text(stances, notes, description='', robot=None):
        return scenario_text(name, description or 'derivation', robot or robot_abs, qstart, env, stances, notes, header)

    def run(stances):
        res = run_scenario(text(stances, ['-'] * len(stances)))
        bad = [(p['index'], p['message']) for p in res['postures'] if not p['success']]
        if bad:
            raise RuntimeError('%s: derivation run failed: %s' % (key, bad))
        return np.array(res['postures'][-1]['q'])

    S = [[F(0, 'left'), F(0, 'right')], [F(0, 'right')], [F(1, 'left'), F(0, 'right')], [F(1, 'left')],
         [F(1, 'left'), F(1, 'right')], [F(1, 'right')], [F(2, 'left'), F(1, 'right')]]
    N = ['double stance on the floor', 'single stance on the right foot (left lifted)',
         'left foot on step 1 (flat)', 'single stance on the left foot', 'both feet on step 1',
         'single stance on the right foot', 'left foot on the left tile of step 2 (banked)']
    q = run(S)
    b, HL = hold_and_contact(cfg, 'hold_left_1', HLf, kin.fk(q)[HLf])
    env.append(b)
    base_grasp = q[:3].copy()
    S.append(S[-1] + [HL])
    N.append('left hand on hold_left_1')
    q = run(S)
    b, HR = hold_and_contact(cfg, 'hold_right_1', HRf, kin.fk(q)[HRf])
    env.append(b)
    S.append(S[-1] + [HR])
    N.append('right hand on hold_right_1')
    H = [HL, HR]
    S += [[F(2, 'left')] + H, [F(2, 'left'), F(2, 'right')] + H, [F(2, 'right')] + H,
          [F(3, 'left'), F(2, 'right')] + H, [F(3, 'left'), F(2, 'right'), HR]]
    N += ['single stance on the left tile of step 2, both hands', 'right foot on the right tile of step 2',
          'single stance on the right tile of step 2, both hands', 'left foot on the left tile of step 3',
          'left hand released']
    q = run(S)
    # re-grasp: the first left hold moved by the pelvis displacement since it was taken
    target = np.array(HL['position']) + (q[:3] - base_grasp)
    stance = S[-1][:2] + [{'frame': HLf, 'type': 'point', 'position': rnd(target), 'friction': 0.8}, HR]
    prob = {'robot': robot_abs, 'q': [float(v) for v in q], 'environment': env, 'stance': stance}
    pj = json.loads(cli(['project', '--json'], prob))
    assert pj['converged'], pj.get('message')
    b, HL2 = hold_at(cfg, 'hold_left_2', HLf, kin.fk(np.array(pj['q']))[HLf][:3, :3], target)
    env.append(b)
    H = [HL2, HR]
    S += [S[-1][:2] + H, [F(3, 'left')] + H, [F(3, 'left'), F(3, 'right')] + H,
          [F(3, 'left'), F(3, 'right'), HL2]]
    N += ['left hand on hold_left_2 (re-grasp further up)', 'single stance on the left tile of step 3, both hands',
          'right foot on the right tile of step 3', 'right hand released: both feet on step 3, left hand']
    assert len(S) == 18
    run(S)
    # measured success over seeds 1-10
    res = run_scenario(text(S, N), ['--repetitions', '10', '--seed', '1'])
    ok = sum(p['success'] for p in res['postures'])
    tot = {}
    for p in res['postures']:
        tot[p['repetition']] = tot.get(p['repetition'], 0.0) + p['time_s']
    reps_ok = sum(all(p['success'] for p in res['postures'] if p['repetition'] == r) for r in tot)
    med = statistics.median(tot.values())
    worst = max(p['time_s'] for p in res['postures'])
    return cfg, S, N, env, qstart, ok, len(res['postures']), reps_ok, med, worst, text, robot_out


def geometry_text(cfg):
    t, h = cfg['tread'], cfg['rise']
    x = [0.22 + i * t for i in range(4)]
    if cfg['bank'] == 'ridge':
        bank = ("each banked 0.25 rad about x as a ridge (left tiles rotated -0.25 rad, right ones +0.25 rad, "
                "each sole's normal leaning outwards)")
    else:
        bank = ("every tile rotated +0.25 rad about x, each tile centred at its step's height, so the two tiles "
                "of a step lie on parallel planes 5 cm apart (chosen for COMAN+ because its ankle roll is "
                "limited to +-0.262 rad: opposite banking left the IK at both ankle-roll limits)")
    return ("step 1 is a flat box (x %.2f-%.2f, top z = %.2f), steps 2 and 3 (x %.2f-%.2f and %.2f-%.2f, tile "
            "top centres at z = %.2f and %.2f) are one tile per foot, %s, so the soles of a double stance are "
            "never co-planar; tread %.2f m, rise %.2f m, feet at |y| = %.3f m, sole contacts (surface, 0.2 x 0.1 m, "
            "mu 0.8) on the tiles' top faces with the tiles' orientation."
            % (x[0], x[1], h, x[1], x[2], x[2], x[3], 2 * h, 3 * h, bank, t, h, cfg['foot_y']))


SEQUENCE_TEXT = (
    "Step-to gait: double stance on the floor, then single stance, double stance on the next step, each "
    "stance one contact more or less than the one before. Both hands are added after the left foot reaches "
    "step 2 and stay for the single stances on the banked tiles; the left hand re-grasps further up before "
    "the last single stance and the right hand lets go at the end (18 stances from a hands-free start make "
    "an odd number of hand changes, so the last stance keeps one hand).")

HAND_TEXT = {
    'talos': (
        "Hand contacts: point contacts (mu 0.8) at gripper_left/right_fingertip_3_link (the open gripper's single "
        "finger) on the top face of small hand-hold bars (boxes 10 x 4 x 2.5 cm: hold_left_1, hold_right_1, "
        "hold_left_2) that lie between the single finger and the two opposite fingers, so no other gripper link "
        "touches them; the fingertip frame sits 5 mm inside its hull, so the fingertip (and the adjacent "
        "gripper_*_inner_single_link, within 1 cm of the contact point) overlap the bar by up to 5 mm, exempt "
        "as touching links; the default touch_tolerance (1 cm) is kept. The holds float (their mounts are not "
        "modelled). Derivation (scripts/derive_stairs.py): the start posture is half_sitting's legs with both "
        "arms solved (URDF kinematics, least squares) to a pre-grasp pose with the single finger on top, "
        "checked feasible and stable by nspg check; each hold is placed 8 cm ahead of the fingertip frame (along "
        "the fingers) of the posture nspg run found (seed 1) for the stance before, with that frame's "
        "orientation, and the re-grasp hold where the first one would be after the pelvis's displacement, "
        "oriented by nspg project onto that stance; so every stance was built from a posture that passed "
        "every check."),
    'coman': (
        "Hand contacts: point contacts (mu 0.8) at l_ball_tip/r_ball_tip, the centre of the ball hand's face, "
        "pressing on the top of small hand-hold blocks (6 x 6 x 4 cm boxes hold_left_1, hold_right_1, "
        "hold_left_2, their top face normal to the tip frame's z); the ball's hull reaches 9 mm beyond the tip "
        "frame, an overlap exempt as the contact link; the default touch_tolerance (1 cm) is kept. The holds "
        "float (their mounts are not modelled). Derivation (scripts/derive_stairs.py): the start posture is the "
        "SRDF's home legs with both arms solved (URDF kinematics, least squares) to a pre-grasp pose with the "
        "ball face down, checked feasible and stable by nspg check; each hold is placed 5 cm under the ball tip "
        "of the posture nspg run found (seed 1) for the stance before, with that frame's orientation, and the "
        "re-grasp hold where the first one would be after the pelvis's displacement, oriented by nspg project "
        "onto that stance; so every stance was built from a posture that passed every check."),
}


def main(keys):
    for key in keys:
        cfg, S, N, env, qstart, ok, calls, reps_ok, med, worst, text, robot_out = derive(key)
        who = 'Talos' if key == 'talos' else 'COMAN+'
        measured = (" Measured with nspg run --repetitions 10 --seed 1 (T = 0.5 s): %d of %d postures found "
                    "(%d of 10 sequences complete); total time of the 18 postures, median over the 10 runs, "
                    "%.3f s; slowest call %.3f s." % (ok, calls, reps_ok, med, worst))
        desc = ('%s climbs a stair of three steps on 18 stances (section 6.1 of the paper): ' % who
                + geometry_text(cfg) + ' ' + SEQUENCE_TEXT + ' ' + HAND_TEXT[key] + measured)
        fn = os.path.join(ROOT, 'scenarios', '%s_stairs.yaml' % key)
        with open(fn, 'w') as f:
            f.write(text(S, N, desc, robot_out))
        print('%s: wrote %s (%d stances; %d/%d postures, %d/10 sequences, median total %.3f s, slowest %.3f s)'
              % (key, fn, len(S), ok, calls, reps_ok, med, worst))


if __name__ == '__main__':
    main(sys.argv[1:] or ['talos', 'coman'])
