/*
 * planet.c - a sun, a planet on its orbit and a moon around the planet,
 * composed from glPushMatrix/glRotate/glTranslate as in the old GL books.
 * The sun is emissive; the planet and moon are lit by a light at the sun.
 *
 *   d / D   advance / go back one day      y / Y   one year
 *   s       smooth / flat shading          Esc     quit
 *
 * -frames N advances N days, one per frame, then stops and prints "ready".
 */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int day = 0, year = 0, frame = 0, stopAfter = 0, smooth = 1;

static void init(void)
{
    GLfloat white[] = { 1.0f, 1.0f, 1.0f, 1.0f };
    glClearColor(0.0f, 0.0f, 0.05f, 1.0f);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
}

static void display(void)
{
    GLfloat sunGlow[] = { 1.0f, 0.85f, 0.3f, 1.0f }, none[] = { 0.0f, 0.0f, 0.0f, 1.0f };
    GLfloat planet[] = { 0.2f, 0.4f, 1.0f, 1.0f }, moon[] = { 0.7f, 0.7f, 0.7f, 1.0f };
    GLfloat atSun[] = { 0.0f, 0.0f, 0.0f, 1.0f };

    glShadeModel(smooth ? GL_SMOOTH : GL_FLAT);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glLightfv(GL_LIGHT0, GL_POSITION, atSun);

    glMaterialfv(GL_FRONT, GL_EMISSION, sunGlow);
    glutSolidSphere(1.0, 32, 16);                         /* the sun */
    glMaterialfv(GL_FRONT, GL_EMISSION, none);

    glRotatef((GLfloat)year, 0.0f, 1.0f, 0.0f);
    glTranslatef(2.6f, 0.0f, 0.0f);
    glPushMatrix();
    glRotatef((GLfloat)day, 0.0f, 1.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, planet);
    glutSolidSphere(0.35, 24, 12);                        /* the planet */
    glPopMatrix();

    glRotatef((GLfloat)(day * 3), 0.0f, 1.0f, 0.0f);
    glTranslatef(0.65f, 0.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, moon);
    glutSolidSphere(0.1, 12, 8);                          /* the moon */

    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5 * w / h, 0.5 * w / h, -0.5, 0.5, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -8.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
}

static void advance(int days)
{
    day = (day + 10 * days + 360) % 360;
    year = (year + days + 360) % 360;
}

static void idle(void)
{
    if (frame >= stopAfter) {
        glFinish();
        printf("ready\n");
        fflush(stdout);
        glutIdleFunc(NULL);
        return;
    }
    frame++;
    advance(1);
    glutPostRedisplay();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    switch (key) {
    case 'd': advance(1); break;
    case 'D': advance(-1); break;
    case 'y': year = (year + 5) % 360; break;
    case 'Y': year = (year + 355) % 360; break;
    case 's': smooth = !smooth; break;
    case 27: exit(0);
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    int i;
    glutInit(&argc, argv);
    for (i = 1; i < argc; i++)
        if (strcmp(argv[i], "-frames") == 0 && i + 1 < argc)
            stopAfter = atoi(argv[++i]);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(500, 350);
    glutCreateWindow("planet");
    printf("GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    if (stopAfter > 0)
        glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
