/*
 * teapots.c - a lit teapot and torus turning on a pedestal, in the style of
 * the old GL teaching books: GLUT callbacks, immediate mode, glMaterial.
 *
 *   s   toggle smooth / flat shading
 *   h   toggle GL_NICEST / GL_FASTEST hints
 *   Esc quit
 *
 * -frames N stops the animation after N frames (the picture stays) and
 * prints "ready", so a script can take a screenshot of a known frame.
 */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int frame = 0, stopAfter = 0, smooth = 1, nicest = 1;

static void init(void)
{
    GLfloat lightPos[] = { 2.0f, 4.0f, 3.0f, 0.0f };
    GLfloat white[] = { 1.0f, 1.0f, 1.0f, 1.0f };
    GLfloat ambient[] = { 0.15f, 0.15f, 0.2f, 1.0f };

    glClearColor(0.1f, 0.1f, 0.18f, 1.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, lightPos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
}

static void material(float r, float g, float b, float shininess)
{
    GLfloat diffuse[4], specular[] = { 0.7f, 0.7f, 0.7f, 1.0f };
    diffuse[0] = r; diffuse[1] = g; diffuse[2] = b; diffuse[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
}

static void display(void)
{
    float angle = 2.0f * (float)frame;

    glShadeModel(smooth ? GL_SMOOTH : GL_FLAT);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, nicest ? GL_NICEST : GL_FASTEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);

    glPushMatrix();                       /* the teapot */
    glTranslatef(-1.1f, 0.0f, 0.0f);
    glRotatef(angle, 0.0f, 1.0f, 0.0f);
    material(0.8f, 0.45f, 0.1f, 40.0f);
    glutSolidTeapot(0.8);
    glPopMatrix();

    glPushMatrix();                       /* the torus */
    glTranslatef(1.3f, 0.0f, 0.0f);
    glRotatef(-angle, 1.0f, 1.0f, 0.0f);
    material(0.2f, 0.5f, 0.9f, 90.0f);
    glutSolidTorus(0.25, 0.6, 24, 36);
    glPopMatrix();

    glPushMatrix();                       /* the pedestal */
    glTranslatef(0.0f, -1.0f, 0.0f);
    glScalef(4.5f, 0.2f, 2.0f);
    material(0.5f, 0.5f, 0.5f, 10.0f);
    glutSolidCube(1.0);
    glPopMatrix();

    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0 * w / h, 1.0 * w / h, -1.0, 1.0, 2.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.5f);
}

static void idle(void)
{
    if (stopAfter && frame >= stopAfter) {
        static int told = 0;
        if (!told) {
            glFinish();
            printf("ready\n");
            fflush(stdout);
            told = 1;
        }
        return;
    }
    frame++;
    glutPostRedisplay();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    switch (key) {
    case 's': smooth = !smooth; glutPostRedisplay(); break;
    case 'h': nicest = !nicest; glutPostRedisplay(); break;
    case 27: exit(0);
    }
}

int main(int argc, char **argv)
{
    int i;
    glutInit(&argc, argv);
    for (i = 1; i < argc; i++)
        if (strcmp(argv[i], "-frames") == 0 && i + 1 < argc)
            stopAfter = atoi(argv[++i]);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 300);
    glutCreateWindow("teapots");
    printf("GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
