#!/usr/bin/env python3
"""Composites laser spots drawn by models other than Marionette's own onto photographs.

A cross-check for a spot detector: `marionette laser dataset` draws its spots with the model the
detector is trained on (core/laser/spot_appearance.h); this draws them independently, so
`marionette laser eval --dataset OUT` shows how the detector does on spots as another renderer,
or another camera, makes them. Labels are written in the dataset's format (annotations.json).

Models (--models, comma-separated):
  gauss      one Gaussian, sigma 1-3.5 px, 120-400 levels, red to pink (green, blue 10-50 %)
  core-halo  an opaque white core (radius 0.8-3 px) in a red Gaussian halo (sigma 2.5-9 px,
             40-180 levels): an over-exposed spot
  moffat     a Moffat profile (heavy tails; alpha 0.6-3 px, beta 1.5-4), 70-1500 levels with
             blooming above full scale, a third smeared along a 3-14 px line (a moving pointer)
  disc       an opaque red disc, radius 1.5-4.5 px: what SpotNet is taught is an LED, not a spot
Each image then goes through a camera (sensor noise, sometimes lens blur, JPEG); a spot that
adds less than 40 levels to every pixel as taken (kMinVisibleSpotContrast; compared with the
same image without it through the same camera) is not drawn and its image is labelled spot-free.

Usage: scripts/composite_spots.py --out DIR --backgrounds DIR[,DIR...] [--count N] [--seed S]
           [--models gauss,core-halo,moffat] [--spot-fraction 0.7] [--native]
  --native  keep each photograph's own size (else a random crop, a third to all of it, scaled
            to 1280x720 and mirrored half the time)
Needs python3-numpy and python3-pil.
"""
import argparse
import glob
import io
import json
import os
import random
import sys

import numpy as np
from PIL import Image, ImageFilter

MIN_VISIBLE = 40  # levels, as kMinVisibleSpotContrast
MODELS = ('gauss', 'core-halo', 'moffat', 'disc')


def backgrounds(dirs):
    files = []
    for d in dirs.split(','):
        if not os.path.isdir(d):
            sys.exit(f'composite_spots.py: --backgrounds {d}: no such directory')
        for pattern in ('*.png', '*.jpg', '*.jpeg', '*.PNG', '*.JPG', '*.JPEG'):
            files += glob.glob(os.path.join(d, pattern))
    files = sorted(set(files))
    if not files:
        sys.exit(f'composite_spots.py: --backgrounds {dirs}: no .png/.jpg photographs')
    return files


def radius2(h, w, u, v):
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
    return (xx - u) ** 2 + (yy - v) ** 2, xx, yy


def draw(a, model, u, v, rng):
    """Adds the spot to float image `a` (H x W x 3, 0..255, unclipped) in place."""
    h, w = a.shape[:2]
    r2, xx, yy = radius2(h, w, u, v)
    if model == 'gauss':
        s = rng.uniform(1.0, 3.5)
        amp = rng.uniform(120, 400)
        tint = np.array([1.0, rng.uniform(0.1, 0.5), rng.uniform(0.1, 0.5)])
        a += amp * np.exp(-r2 / (2 * s * s))[..., None] * tint
    elif model == 'core-halo':
        rc, sh, amp = rng.uniform(0.8, 3.0), rng.uniform(2.5, 9.0), rng.uniform(40, 180)
        tint = np.array([1.0, rng.uniform(0.05, 0.3), rng.uniform(0.05, 0.3)])
        a += amp * np.exp(-r2 / (2 * sh * sh))[..., None] * tint
        core = np.clip(rc + 0.7 - np.sqrt(r2), 0, 1)[..., None]
        white = np.array([255, rng.uniform(200, 255), rng.uniform(200, 255)])
        a[:] = a * (1 - core) + core * white
    elif model == 'moffat':
        al, be = rng.uniform(0.6, 3.0), rng.uniform(1.5, 4.0)
        length = rng.choice([0.0, 0.0, rng.uniform(3, 14)])
        angle = rng.uniform(0, np.pi)
        n = 7 if length else 1
        profile = np.zeros((h, w), np.float32)
        for k in range(n):
            t = (k / (n - 1) - 0.5) * length if n > 1 else 0.0
            d2 = (xx - u - t * np.cos(angle)) ** 2 + (yy - v - t * np.sin(angle)) ** 2
            profile += 1.0 / (1 + d2 / (al * al)) ** be
        profile /= n
        amp = np.exp(rng.uniform(np.log(70), np.log(1500)))
        tint = np.array([1.0, rng.uniform(0.03, 0.4), rng.uniform(0.03, 0.6)])
        a += amp * profile[..., None] * tint
        # Blooming: light above full scale spills into all channels and onto the neighbours.
        over = np.clip(a[..., 0] - 255, 0, None)
        glow = Image.fromarray(np.clip(over / 4, 0, 255).astype(np.uint8)).filter(ImageFilter.GaussianBlur(1.5))
        glow = np.asarray(glow).astype(np.float32)
        a[..., 0] += glow
        a[..., 1] += 0.6 * over + 0.3 * glow
        a[..., 2] += 0.5 * over + 0.3 * glow
    elif model == 'disc':
        rd, alpha = rng.uniform(1.5, 4.5), rng.uniform(0.7, 1.0)
        disc = (np.clip(rd + 0.5 - np.sqrt(r2), 0, 1) * alpha)[..., None]
        colour = np.array([rng.uniform(220, 255), rng.uniform(20, 90), rng.uniform(20, 90)])
        a[:] = a * (1 - disc) + disc * colour
    else:
        raise ValueError(model)  # main() admits only MODELS


def main():
    p = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    p.add_argument('--out', required=True)
    p.add_argument('--backgrounds', required=True)
    p.add_argument('--count', type=int, default=300)
    p.add_argument('--seed', type=int, default=1)
    p.add_argument('--models', default='gauss,core-halo,moffat')
    p.add_argument('--spot-fraction', type=float, default=0.7)
    p.add_argument('--native', action='store_true')
    o = p.parse_args()
    if o.count < 1:
        sys.exit('composite_spots.py: --count: expected a positive number of images')
    if not 0 <= o.spot_fraction <= 1:
        sys.exit('composite_spots.py: --spot-fraction: expected a fraction in [0, 1]')
    models = o.models.split(',')
    for m in models:
        if m not in MODELS:
            sys.exit(f'composite_spots.py: --models: unknown model "{m}" ({", ".join(MODELS)})')
    photos = backgrounds(o.backgrounds)
    rng = random.Random(o.seed)
    noise_rng = np.random.default_rng(o.seed)
    os.makedirs(os.path.join(o.out, 'images'), exist_ok=True)
    images, spots = [], 0
    for i in range(o.count):
        photo = rng.choice(photos)
        src = Image.open(photo).convert('RGB')
        if o.native:
            img = src
        else:
            W, H = src.size
            f = rng.uniform(0.35, 1.0)
            cw, ch = int(W * f), int(W * f * 9 / 16)
            if ch > H:
                ch, cw = int(H * f), int(H * f * 16 / 9)
            cw, ch = max(16, min(cw, W)), max(9, min(ch, H))
            x0, y0 = rng.randint(0, W - cw), rng.randint(0, H - ch)
            img = src.crop((x0, y0, x0 + cw, y0 + ch)).resize((1280, 720), Image.BILINEAR)
            if rng.random() < 0.5:
                img = img.transpose(Image.FLIP_LEFT_RIGHT)
        a = np.clip(np.asarray(img).astype(np.float32) * rng.uniform(0.6, 1.3), 0, 255)  # exposure
        h, w = a.shape[:2]
        noise = noise_rng.normal(0, rng.uniform(1, 6), a.shape)
        blur = rng.uniform(0.3, 0.9) if rng.random() < 0.4 else 0.0
        quality = rng.randint(70, 95)

        def camera(x):  # sensor noise, lens blur, JPEG: the same for the image with and without the spot
            out = Image.fromarray(np.clip(x + noise, 0, 255).astype(np.uint8))
            if blur:
                out = out.filter(ImageFilter.GaussianBlur(blur))
            buffer = io.BytesIO()
            out.save(buffer, format='JPEG', quality=quality)
            return buffer.getvalue()

        model, uv = 'none', None
        jpeg = camera(a)
        if rng.random() < o.spot_fraction and w > 24 and h > 24:
            model = rng.choice(models)
            u, v = rng.uniform(12, w - 12), rng.uniform(12, h - 12)
            spot = a.copy()
            draw(spot, model, u, v, rng)
            with_spot = camera(np.clip(spot, 0, 255))
            # Visible as taken: what the spot adds after the camera, within 20 px of its centre.
            y0, y1, x0, x1 = max(0, int(v) - 20), min(h, int(v) + 21), max(0, int(u) - 20), min(w, int(u) + 21)
            seen = np.asarray(Image.open(io.BytesIO(with_spot))).astype(int)[y0:y1, x0:x1]
            plain = np.asarray(Image.open(io.BytesIO(jpeg))).astype(int)[y0:y1, x0:x1]
            if (seen - plain).max() >= MIN_VISIBLE:
                uv, jpeg = [u, v], with_spot
            else:
                model = 'none'
        name = f'{i:06d}.jpg'
        with open(os.path.join(o.out, 'images', name), 'wb') as f:
            f.write(jpeg)
        spots += uv is not None
        images.append({'id': i, 'file_name': 'images/' + name, 'width': w, 'height': h, 'has_spot': uv is not None,
                       'center_uv': uv, 'source': model, 'surface': 'photo', 'background': os.path.basename(photo)})
    coco = {'info': {'description': 'laser spots composited by scripts/composite_spots.py', 'seed': o.seed,
                     'models': models},
            'images': images, 'annotations': [], 'categories': [{'id': 1, 'name': 'laser_spot'}]}
    with open(os.path.join(o.out, 'annotations.json'), 'w') as f:
        json.dump(coco, f)
    print(json.dumps({'images': o.count, 'with_spot': spots, 'without_spot': o.count - spots}))


if __name__ == '__main__':
    main()
