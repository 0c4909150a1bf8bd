#!/usr/bin/python3
"""The PyTorch peer of examples/pendulum_sac.cpp: the same SAC on the same Pendulum, timed.

Pendulum swing-up with Gymnasium's dynamics (max torque 2, dt 0.05, 200 steps, reward
-(θ² + 0.1 θ̇² + 0.001 u²)), written out in Python as the example writes it in C++. SAC as in
../shared/reference/torch_sac_update.py (twin critics, tanh-Gaussian actor, auto-tuned α,
soft target update τ = 0.005, γ = 0.99), with the example's settings: 2 x 256 ReLU, batch 128,
lr 1e-3 for actor, critics and α, replay 100 000, 1000 uniform random steps before learning,
then one update per step and the example's exploration (ε-greedy with ε_k = 0.1 · 0.995^k,
otherwise the policy sample plus Gaussian noise of σ_k = 0.1 · 0.995^k, episode k), the LR
constant. The critics step first, then the actor on the updated critics (the usual PyTorch
order; uavnav's update computes both from the same critics). After training: the mean return of
10 deterministic episodes (tanh of the mean).

Prints one line: `torch pendulum: steps N, train_seconds S, mean_return R, threads T`.

Usage: /usr/bin/python3 bench/torch_pendulum_sac.py [steps (20000)] [threads (1)] [seed (1)]
"""
import math
import random
import sys
import time

import torch
import torch.nn as nn
import torch.nn.functional as F

steps = int(sys.argv[1]) if len(sys.argv) > 1 else 20000
torch.set_num_threads(int(sys.argv[2]) if len(sys.argv) > 2 else 1)
seed = int(sys.argv[3]) if len(sys.argv) > 3 else 1
torch.manual_seed(seed)
random.seed(seed)

O, A, H, B, LR = 3, 1, 256, 128, 1e-3


class Pendulum:
    def reset(self, rng):
        self.theta, self.speed, self.steps = rng.uniform(-math.pi, math.pi), rng.uniform(-1, 1), 0
        return self.observe()

    def step(self, action):
        u = 2.0 * min(max(action, -1.0), 1.0)
        th = math.remainder(self.theta, 2 * math.pi)
        reward = -(th * th + 0.1 * self.speed * self.speed + 0.001 * u * u)
        self.speed = min(max(self.speed + (15.0 * math.sin(self.theta) + 3.0 * u) * 0.05, -8.0), 8.0)
        self.theta += self.speed * 0.05
        self.steps += 1
        return self.observe(), reward, self.steps >= 200

    def observe(self):
        return [math.cos(self.theta), math.sin(self.theta), self.speed]


def mlp(i, o):
    return nn.Sequential(nn.Linear(i, H), nn.ReLU(), nn.Linear(H, H), nn.ReLU(), nn.Linear(H, o))


class Actor(nn.Module):
    def __init__(self):
        super().__init__()
        self.body = nn.Sequential(nn.Linear(O, H), nn.ReLU(), nn.Linear(H, H), nn.ReLU())
        self.mu, self.log_std = nn.Linear(H, A), nn.Linear(H, A)

    def forward(self, x):
        h = self.body(x)
        mu, log_std = self.mu(h), self.log_std(h).clamp(-20, 2)
        std = log_std.exp()
        e = torch.randn_like(mu)
        a = torch.tanh(mu + std * e)
        lp = (-0.5 * e.pow(2) - log_std - 0.9189385).sum(1) - torch.log(1 - a.pow(2) + 1e-6).sum(1)
        return a, lp, torch.tanh(mu)


actor, q1, q2, t1, t2 = Actor(), mlp(O + A, 1), mlp(O + A, 1), mlp(O + A, 1), mlp(O + A, 1)
t1.load_state_dict(q1.state_dict())
t2.load_state_dict(q2.state_dict())
log_alpha = torch.full((1,), math.log(0.2), requires_grad=True)
opt_actor = torch.optim.Adam(actor.parameters(), LR)
opt_critic = torch.optim.Adam(list(q1.parameters()) + list(q2.parameters()), LR)
opt_alpha = torch.optim.Adam([log_alpha], LR)
critic_params = list(q1.parameters()) + list(q2.parameters())
target_params = list(t1.parameters()) + list(t2.parameters())

N = 100000
S, Aa, R, S2, D = (torch.zeros(N, O), torch.zeros(N, A), torch.zeros(N, 1), torch.zeros(N, O),
                   torch.zeros(N, 1))
size, added = 0, 0


def update():
    idx = torch.randint(0, size, (B,))
    s, a, r, s2, d = S[idx], Aa[idx], R[idx], S2[idx], D[idx]
    with torch.no_grad():
        a2, lp2, _ = actor(s2)
        x2 = torch.cat([s2, a2], 1)
        y = r + 0.99 * (1 - d) * (torch.min(t1(x2), t2(x2)) - log_alpha.exp() * lp2[:, None])
    x = torch.cat([s, a], 1)
    loss_q = F.mse_loss(q1(x), y) + F.mse_loss(q2(x), y)
    opt_critic.zero_grad()
    loss_q.backward()
    opt_critic.step()
    an, lp, _ = actor(s)
    xn = torch.cat([s, an], 1)
    loss_a = (log_alpha.exp().detach() * lp - torch.min(q1(xn), q2(xn)).squeeze(1)).mean()
    opt_actor.zero_grad()
    loss_a.backward()
    opt_actor.step()
    loss_alpha = -(log_alpha * (lp.detach() - A)).mean()
    opt_alpha.zero_grad()
    loss_alpha.backward()
    opt_alpha.step()
    with torch.no_grad():
        for p, tp in zip(critic_params, target_params):
            tp.mul_(0.995).add_(0.005 * p)


env = Pendulum()
rng = random.Random(seed)
start = time.perf_counter()
episode, t = 0, 0
while t < steps:
    obs, done = env.reset(rng), False
    epsilon, sigma = 0.1 * 0.995 ** episode, 0.1 * 0.995 ** episode
    while not done:
        if t < 1000:
            action = rng.uniform(-1, 1)
        else:
            with torch.no_grad():
                action = actor(torch.tensor([obs]))[0].item()
            if rng.random() < epsilon:
                action = rng.uniform(-1, 1)
            else:
                action = min(max(action + rng.gauss(0, sigma), -1.0), 1.0)
        next_obs, reward, done = env.step(action)
        i = added % N
        S[i], Aa[i], R[i], S2[i] = torch.tensor(obs), action, reward, torch.tensor(next_obs)
        size, added = min(size + 1, N), added + 1
        obs = next_obs
        t += 1
        if t >= 1000:
            update()
    episode += 1
train_seconds = time.perf_counter() - start

returns = []
eval_rng = random.Random(1234)
for _ in range(10):
    obs, done, ret = env.reset(eval_rng), False, 0.0
    while not done:
        with torch.no_grad():
            action = actor(torch.tensor([obs]))[2].item()
        obs, reward, done = env.step(action)
        ret += reward
    returns.append(ret)
print(f"torch pendulum: steps {t}, train_seconds {train_seconds:.1f}, "
      f"mean_return {sum(returns) / len(returns):.1f}, threads {torch.get_num_threads()}")
