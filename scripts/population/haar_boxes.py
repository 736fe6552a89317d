#!/usr/bin/python3
"""Face boxes for photos that have no dlib annotation (dev-time helper of make_population.mjs).

Runs OpenCV's frontal-face Haar cascade (Debian python3-opencv + opencv-data) on each photo and
prints one line per box: file, box number, x, y, w, h (pixels of the photo, after the optional
clockwise rotation). With --preview DIR it also writes DIR/<photo>.png with the numbered boxes
drawn, to pick the boxes (and say who is who) by eye. The boxes chosen were copied by hand into
faces.json, which make_population.mjs reads; this helper is not run by it.

  /usr/bin/python3 haar_boxes.py [--rotate 90] [--min 60] [--preview DIR] PHOTO...
"""
import argparse
import os

import cv2

CASCADE = "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("photos", nargs="+")
    ap.add_argument("--rotate", type=int, default=0, choices=[0, 90, 180, 270],
                    help="rotate the photo clockwise first (kphotoalbum index.xml 'angle')")
    ap.add_argument("--min", type=int, default=40, help="smallest face side in pixels")
    ap.add_argument("--preview", default="")
    a = ap.parse_args()
    cascade = cv2.CascadeClassifier(CASCADE)
    turns = {90: cv2.ROTATE_90_CLOCKWISE, 180: cv2.ROTATE_180, 270: cv2.ROTATE_90_COUNTERCLOCKWISE}
    for path in a.photos:
        img = cv2.imread(path, cv2.IMREAD_COLOR | cv2.IMREAD_IGNORE_ORIENTATION)
        if a.rotate:
            img = cv2.rotate(img, turns[a.rotate])
        grey = cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)
        boxes = cascade.detectMultiScale(grey, scaleFactor=1.1, minNeighbors=5, minSize=(a.min, a.min))
        boxes = sorted((tuple(int(v) for v in b) for b in boxes), key=lambda b: (b[1] // 100, b[0]))
        name = os.path.basename(path)
        for k, (x, y, w, h) in enumerate(boxes):
            print(f"{name} {k} {x} {y} {w} {h}")
            if a.preview:
                cv2.rectangle(img, (x, y), (x + w, y + h), (0, 255, 0), 2)
                cv2.putText(img, str(k), (x + 3, y + 22), cv2.FONT_HERSHEY_SIMPLEX, 0.8, (0, 255, 255), 2)
        if a.preview:
            os.makedirs(a.preview, exist_ok=True)
            cv2.imwrite(os.path.join(a.preview, name.rsplit(".", 1)[0] + ".png"), img)


if __name__ == "__main__":
    main()
